# Shared build settings and helpers for motid targets.

add_library(motid_build_options INTERFACE)
target_compile_options(motid_build_options INTERFACE -Wall -Wextra -Wpedantic)
if(MOTID_WERROR)
  target_compile_options(motid_build_options INTERFACE -Werror)
endif()
if(MOTID_SANITIZE)
  target_compile_options(motid_build_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                      -fno-sanitize-recover=undefined)
  target_link_options(motid_build_options INTERFACE -fsanitize=address,undefined)
endif()
if(MOTID_TSAN)
  target_compile_options(motid_build_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(motid_build_options INTERFACE -fsanitize=thread)
endif()
if(MOTID_NATIVE)
  target_compile_options(motid_build_options INTERFACE -march=native)
endif()
install(TARGETS motid_build_options EXPORT motidTargets)

# motid_add_library(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates target motid_<name> with alias motid::<name>, headers in include/.
function(motid_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target motid_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(motid::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME motid_${name} POSITION_INDEPENDENT_CODE ON
                                             EXPORT_NAME ${name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS}
                                  $<BUILD_INTERFACE:motid_build_options>)
  install(TARGETS ${target} EXPORT motidTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# motid_add_test(<name> SOURCES ... DEPS ... [LABELS ...])
function(motid_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main motid_build_options)
  set(props ENVIRONMENT "MOTID_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(ARG_LABELS)
    list(APPEND props LABELS "${ARG_LABELS}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES ${props})
endfunction()

# motid_add_benchmark(<name> SOURCES ... DEPS ...)
function(motid_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark motid_build_options)
endfunction()
