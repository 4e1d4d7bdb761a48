add_library(motid_test_support STATIC support/random_state.cc support/finite_difference.cc
  support/malloc_counter.cc)
add_library(motid::test_support ALIAS motid_test_support)
target_include_directories(motid_test_support PUBLIC support)
target_link_libraries(motid_test_support PUBLIC motid::model PRIVATE motid_build_options)

find_package(orocos_kdl REQUIRED)
add_library(motid_kdl_support STATIC support/kdl_chain.cc)
add_library(motid::kdl_support ALIAS motid_kdl_support)
target_include_directories(motid_kdl_support PUBLIC support ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(motid_kdl_support PUBLIC motid::model ${orocos_kdl_LIBRARIES}
                      PRIVATE motid_build_options)

find_package(Ceres REQUIRED)
add_library(motid_autodiff_support INTERFACE)
add_library(motid::autodiff_support ALIAS motid_autodiff_support)
target_include_directories(motid_autodiff_support INTERFACE support)
target_link_libraries(motid_autodiff_support INTERFACE motid::model Ceres::ceres)

# ---- the motid command (tests/apps/: one file per subcommand on a shared runner) and the
# installed package (tests/install/) ----
if(TARGET motid)
  find_package(yaml-cpp REQUIRED)
  motid_add_test(app_test
    SOURCES apps/app_runner.cc apps/command_and_eval_test.cc apps/jacobian_test.cc
            apps/convert_test.cc apps/render_test.cc apps/optimize_test.cc apps/identify_test.cc
            apps/calibrate_test.cc apps/excite_test.cc apps/dynamics_test.cc
            apps/chaining_test.cc
    DEPS motid::cmtm motid::io motid_simulated_mocap yaml-cpp LABELS app)
  target_compile_definitions(app_test PRIVATE MOTID_APP_PATH="$<TARGET_FILE:motid>"
                                              MOTID_PROJECT_VERSION="${PROJECT_VERSION}")
  add_dependencies(app_test motid)
  # The config layer of the command in-process: its error texts are pinned here.
  motid_add_test(app_config_test SOURCES apps/config_test.cc DEPS motid_app LABELS app)
endif()

# The library graph of docs/design/architecture.md holds in the code, and its checker fails on a
# forbidden include.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME include_graph
         COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/tools/check_include_graph"
                 --root "${PROJECT_SOURCE_DIR}")
add_test(NAME include_graph_checker
         COMMAND Python3::Interpreter
                 "${CMAKE_CURRENT_SOURCE_DIR}/include_graph/check_include_graph_test.py"
                 "${PROJECT_SOURCE_DIR}/tools/check_include_graph")

# Every `motid ...` command of README.md and docs/*.md (tests/docs/doc_commands.py): synopsis lines
# against --help, the examples run from the repository root; long runs shortened, and run as
# written under the `slow` label.
if(TARGET motid)
  add_test(NAME docs_commands
           COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_commands.py"
                   --motid "$<TARGET_FILE:motid>" --root "${PROJECT_SOURCE_DIR}")
  set_tests_properties(docs_commands PROPERTIES LABELS docs TIMEOUT 1200)
  add_test(NAME docs_commands_full
           COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_commands.py"
                   --motid "$<TARGET_FILE:motid>" --root "${PROJECT_SOURCE_DIR}" --full)
  set_tests_properties(docs_commands_full PROPERTIES LABELS slow TIMEOUT 7200)
endif()

# Every plot axis of the commands and libraries names its quantity and unit.
add_test(NAME plot_axis_units
         COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/plot_units/check_plot_units.py"
                 "${PROJECT_SOURCE_DIR}")

add_test(NAME install_consumer
  COMMAND "${CMAKE_COMMAND}"
          "-DMOTID_BUILD_DIR=${PROJECT_BINARY_DIR}"
          "-DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer"
          "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test"
          "-DGENERATOR=${CMAKE_GENERATOR}"
          "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
          "-DBUILD_TYPE=${CMAKE_BUILD_TYPE}"
          "-DCOMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
          "-DSANITIZE=${MOTID_SANITIZE}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.cmake")
set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 600)

# The io readers' libFuzzer harnesses (tests/fuzz, built by tools/fuzz with clang), 20 s each.
# Label `fuzz`: tools/test runs it only with --fuzz.
find_program(MOTID_CLANGXX clang++)
if(MOTID_CLANGXX)
  add_test(NAME fuzz_readers
           COMMAND "${PROJECT_SOURCE_DIR}/tools/fuzz" 20
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(fuzz_readers PROPERTIES LABELS fuzz TIMEOUT 900
                       ENVIRONMENT "MOTID_FUZZ_BUILD_DIR=${PROJECT_BINARY_DIR}/fuzz")
endif()

# The paper's Sec. V optimization end to end (a minute or two on 2 cores): label `slow`.
if(TARGET motid)
  add_test(NAME optimize_spherical5_example
    COMMAND "${CMAKE_COMMAND}" "-DMOTID=$<TARGET_FILE:motid>"
            "-DCONFIG=${PROJECT_SOURCE_DIR}/data/examples/spherical5.yaml"
            "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/optimize_spherical5"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/optimize_example_check.cmake")
  set_tests_properties(optimize_spherical5_example PROPERTIES LABELS slow TIMEOUT 1200)
endif()
