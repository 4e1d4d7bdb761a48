# The Python package `motid`: the pybind11 extension module _motid over the libraries and the
# pure-Python package around it (python/motid/). The build tree's package sits in
# <build>/python/motid, so `PYTHONPATH=<build>/python python3 -c "import motid"` works without
# installing; `cmake --install` puts it into the prefix's site-packages (MOTID_PYTHON_INSTALL_DIR).

if(MOTID_SANITIZE)
  # An instrumented extension module needs the sanitizer runtimes preloaded into python3.
  message(STATUS "motid Python module: skipped in sanitizer builds")
  return()
endif()

# The interpreter must have NumPy: the first python3 on PATH that does, else the system one
# (Debian's python3-numpy installs for /usr/bin/python3). -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE)
  find_program(MOTID_PYTHON_ON_PATH python3)
  foreach(candidate IN ITEMS "${MOTID_PYTHON_ON_PATH}" /usr/bin/python3)
    if(candidate AND EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy"
                      RESULT_VARIABLE motid_numpy_missing OUTPUT_QUIET ERROR_QUIET)
      if(NOT motid_numpy_missing)
        set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "Python interpreter of the motid package")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "motid Python module: skipped (needs python3-dev and pybind11-dev; see "
                 "docs/dependencies.md)")
  return()
endif()
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy"
                RESULT_VARIABLE motid_numpy_missing OUTPUT_QUIET ERROR_QUIET)
if(motid_numpy_missing)
  message(STATUS "motid Python module: skipped (${Python3_EXECUTABLE} has no NumPy: python3-numpy)")
  return()
endif()

if(NOT DEFINED MOTID_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND "${Python3_EXECUTABLE}" -c
            "import sysconfig; import os; print(os.path.normpath(sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '.', 'base': '.'})))"
    OUTPUT_VARIABLE motid_site OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(MOTID_PYTHON_INSTALL_DIR "${motid_site}" CACHE STRING
      "Where cmake --install puts the motid Python package, relative to the prefix")
endif()

message(STATUS "motid Python module: for ${Python3_EXECUTABLE} (${Python3_VERSION}), installed into <prefix>/${MOTID_PYTHON_INSTALL_DIR}")
set(MOTID_PYTHON_PACKAGE_DIR "${CMAKE_CURRENT_BINARY_DIR}/motid")

# Bindings are split by library so that a change recompiles one small file.
pybind11_add_module(_motid MODULE NO_EXTRAS
  src/module.cc src/errors.cc src/arrays.cc src/bind_model.cc src/bind_dynamics.cc
  src/bind_regressor.cc src/bind_trajectory.cc)
target_link_libraries(_motid PRIVATE motid::cmtm motid::ident motid::bspline motid_build_options)
target_compile_definitions(_motid PRIVATE MOTID_VERSION="${PROJECT_VERSION}")
# The pipelines read the configs of the motid command with its own config layer: the command's
# code as a library where the build has one (motid_app), else its config sources.
if(TARGET motid_app)
  set_target_properties(motid_app PROPERTIES POSITION_INDEPENDENT_CODE ON)
  set(motid_python_config motid_app)
elseif(TARGET motid)
  find_package(yaml-cpp REQUIRED)
  find_package(CLI11 CONFIG REQUIRED)
  set(motid_app_dir "${PROJECT_SOURCE_DIR}/apps/motid")
  add_library(motid_python_config STATIC "${motid_app_dir}/common.cc"
                                         "${motid_app_dir}/optimize_config.cc")
  target_include_directories(motid_python_config PUBLIC "${motid_app_dir}")
  target_link_libraries(motid_python_config PUBLIC motid::motion motid::viz yaml-cpp CLI11::CLI11
                                            PRIVATE motid_build_options)
  set_target_properties(motid_python_config PROPERTIES POSITION_INDEPENDENT_CODE ON)
  set(motid_python_config motid_python_config)
endif()
if(motid_python_config)
  target_sources(_motid PRIVATE src/bind_pipelines.cc)
  if(TARGET motid_app)  # the request readers of calibrate, identify, excite and dynamics
    target_sources(_motid PRIVATE src/bind_commands.cc)
    target_compile_definitions(_motid PRIVATE MOTID_PYTHON_COMMANDS)
  endif()
  target_link_libraries(_motid PRIVATE ${motid_python_config})
  target_compile_definitions(_motid PRIVATE MOTID_PYTHON_PIPELINES)
endif()
set_target_properties(_motid PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${MOTID_PYTHON_PACKAGE_DIR}"
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

set(motid_python_files __init__.py _pipelines.py __init__.pyi py.typed)
foreach(file IN LISTS motid_python_files)
  configure_file(motid/${file} "${MOTID_PYTHON_PACKAGE_DIR}/${file}" COPYONLY)
endforeach()

install(TARGETS _motid LIBRARY DESTINATION "${MOTID_PYTHON_INSTALL_DIR}/motid")
list(TRANSFORM motid_python_files PREPEND motid/)
install(FILES ${motid_python_files} DESTINATION "${MOTID_PYTHON_INSTALL_DIR}/motid")

if(MOTID_BUILD_TESTS)
  add_test(NAME python_pytest
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/tests/run_pytest.py"
            "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  add_test(NAME python_import_build_tree
    COMMAND "${Python3_EXECUTABLE}" -c "import motid; print(motid.__version__)")
  set_tests_properties(python_pytest python_import_build_tree PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};MOTID_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    LABELS python)
  if(TARGET motid)  # the bindings are compared with the motid command
    set_property(TEST python_pytest APPEND PROPERTY ENVIRONMENT "MOTID_EXE=$<TARGET_FILE:motid>")
  endif()
  set_tests_properties(python_import_build_tree PROPERTIES
    PASS_REGULAR_EXPRESSION "^${PROJECT_VERSION}\n$")
  add_test(NAME python_import_installed
    COMMAND "${CMAKE_COMMAND}" "-DMOTID_BUILD_DIR=${CMAKE_BINARY_DIR}"
            "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test"
            "-DPYTHON=${Python3_EXECUTABLE}" "-DSITE_DIR=${MOTID_PYTHON_INSTALL_DIR}"
            "-DEXPECTED_VERSION=${PROJECT_VERSION}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/tests/run_install_test.cmake")
  set_tests_properties(python_import_installed PROPERTIES LABELS "python;install" TIMEOUT 600)
endif()
