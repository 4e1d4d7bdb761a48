cmake_minimum_required(VERSION 3.22)
project(motid VERSION 0.1.0 DESCRIPTION "Motion identification and optimization by CMTM" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MOTID_BUILD_TESTS "Build the GoogleTest suites" ON)
option(MOTID_BUILD_APPS "Build the motid command" ON)
option(MOTID_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MOTID_WERROR "Treat compiler warnings as errors" OFF)
option(MOTID_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MOTID_NATIVE "Compile for the host CPU (-march=native); only safe when no prebuilt Eigen-using library (KDL, Ceres) is linked into the same binary" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(MotidHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

if(MOTID_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(MOTID_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(libs)
if(MOTID_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(MOTID_BUILD_TESTS)
  add_subdirectory(tests)
  if(MOTID_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
  endif()
endif()

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/motidConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/motidConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/motid")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/motidConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/motidConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/motidConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/motid")
install(EXPORT motidTargets NAMESPACE motid:: DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/motid")
