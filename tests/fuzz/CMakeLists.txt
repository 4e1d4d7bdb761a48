# libFuzzer harnesses for the motid io readers (TRC, C3D and its force-platform parameters,
# marker-set YAML, MOT/STO, CSV), the URDF and .osim readers and the config layer of the motid
# command (fuzz_config, when an installed motid is found: see below).
#
# Standalone, as tools/fuzz builds them (clang only):
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
# Inside the main build: add_subdirectory(fuzz) to tests/CMakeLists.txt and configure with
# -DMOTID_BUILD_FUZZERS=ON and a clang compiler.
#
# The io sources are compiled here once more, instrumented for coverage and with AddressSanitizer
# and UndefinedBehaviorSanitizer, so the harnesses do not depend on how the main build is set up.
cmake_minimum_required(VERSION 3.22)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(motid_fuzz LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  endif()
  option(MOTID_BUILD_FUZZERS "Build the libFuzzer harnesses (clang only)" ON)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
else()
  option(MOTID_BUILD_FUZZERS "Build the libFuzzer harnesses (clang only)" OFF)
endif()

if(NOT MOTID_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MOTID_BUILD_FUZZERS needs clang (libFuzzer); configure with "
                      "-DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(yaml-cpp REQUIRED)

get_filename_component(motid_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(io_dir "${motid_root}/libs/io")
file(GLOB io_sources CONFIGURE_DEPENDS "${io_dir}/src/*.cc" "${motid_root}/libs/core/src/*.cc")

set(sanitizers address,undefined)
add_library(motid_io_fuzz STATIC ${io_sources})
# io needs core (motid/core/error.h, the atomic writer) and the headers of spatial
# (motid/spatial/types.h).
target_include_directories(motid_io_fuzz PUBLIC "${io_dir}/include"
  "${motid_root}/libs/core/include" "${motid_root}/libs/spatial/include"
  PRIVATE "${io_dir}/src")
target_link_libraries(motid_io_fuzz PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
target_compile_options(motid_io_fuzz PRIVATE -fsanitize=fuzzer-no-link,${sanitizers}
  -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)

# The URDF reader: model and spatial sources, instrumented the same way, with urdfdom, TinyXML,
# console_bridge and assimp as the main build uses them.
find_package(urdfdom REQUIRED)
find_package(urdfdom_headers REQUIRED)
find_package(console_bridge REQUIRED)
find_package(assimp REQUIRED)
find_path(MOTID_TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(MOTID_TINYXML_LIBRARY tinyxml REQUIRED)
file(GLOB model_sources CONFIGURE_DEPENDS "${motid_root}/libs/model/src/*.cc"
  "${motid_root}/libs/spatial/src/*.cc" "${motid_root}/libs/core/src/*.cc")
add_library(motid_model_fuzz STATIC ${model_sources})
target_include_directories(motid_model_fuzz PUBLIC "${motid_root}/libs/model/include"
  "${motid_root}/libs/spatial/include" "${motid_root}/libs/core/include" PRIVATE "${motid_root}/libs/model/src")
target_include_directories(motid_model_fuzz SYSTEM PRIVATE ${MOTID_TINYXML_INCLUDE_DIR})
target_link_libraries(motid_model_fuzz PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model
  urdfdom_headers::urdfdom_headers console_bridge::console_bridge assimp::assimp
  ${MOTID_TINYXML_LIBRARY})
target_compile_options(motid_model_fuzz PRIVATE -fsanitize=fuzzer-no-link,${sanitizers}
  -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)

foreach(reader trc c3d c3d_force_plate marker_set opensim_table csv urdf osim)
  add_executable(fuzz_${reader} ${reader}_fuzzer.cc)
  if(reader STREQUAL urdf OR reader STREQUAL osim)
    target_link_libraries(fuzz_${reader} PRIVATE motid_model_fuzz)
  else()
    target_link_libraries(fuzz_${reader} PRIVATE motid_io_fuzz)
  endif()
  target_compile_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,${sanitizers}
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,${sanitizers})
endforeach()

# The config layer of the motid command (apps/motid: config.cc and the request readers of excite,
# optimize, calibrate and dynamics). Only these sources are instrumented; the libraries below
# them come from an installed motid (CMAKE_PREFIX_PATH; tools/fuzz builds and installs them), so
# the harness does not rebuild the whole project with clang.
find_package(motid CONFIG QUIET)
if(motid_FOUND)
  find_package(CLI11 CONFIG REQUIRED)
  set(app_dir "${motid_root}/apps/motid")
  add_executable(fuzz_config config_fuzzer.cc "${app_dir}/config.cc" "${app_dir}/common.cc"
    "${app_dir}/parameters_config.cc" "${app_dir}/excite_config.cc"
    "${app_dir}/optimize_config.cc" "${app_dir}/calibrate_config.cc"
    "${app_dir}/dynamics_config.cc")
  target_include_directories(fuzz_config PRIVATE "${app_dir}")
  target_link_libraries(fuzz_config PRIVATE motid::cmtm motid::io motid::motion motid::viz
    motid::ident motid::calib motid::excite motid::dynamics CLI11::CLI11 yaml-cpp)
  target_compile_options(fuzz_config PRIVATE -fsanitize=fuzzer,${sanitizers}
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  target_link_options(fuzz_config PRIVATE -fsanitize=fuzzer,${sanitizers})
else()
  message(STATUS "fuzz_config: no installed motid found (set CMAKE_PREFIX_PATH); not built")
endif()
