# Installs a motid build tree into a fresh prefix and imports the Python package from there, from
# a folder outside the source and build trees. Run as a CTest script:
#   cmake -DMOTID_BUILD_DIR=... -DWORK_DIR=... -DPYTHON=... -DSITE_DIR=... -DEXPECTED_VERSION=...
#         -P run_install_test.cmake
cmake_minimum_required(VERSION 3.22)

foreach(var MOTID_BUILD_DIR WORK_DIR PYTHON SITE_DIR EXPECTED_VERSION)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_install_test.cmake needs -D${var}=...")
  endif()
endforeach()

set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

execute_process(COMMAND "${CMAKE_COMMAND}" --install "${MOTID_BUILD_DIR}" --prefix "${prefix}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${out}\n${err}")
endif()

set(site "${prefix}/${SITE_DIR}")
if(NOT EXISTS "${site}/motid/__init__.py" OR NOT EXISTS "${site}/motid/__init__.pyi")
  message(FATAL_ERROR "the motid package is not in ${site}")
endif()

# The package must come from the prefix, not from a build tree on the path.
execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env "PYTHONPATH=${site}" "${PYTHON}" -c
          "import motid; print(motid.__version__); print(motid.__file__); print(motid.load('serial3').nv)"
  WORKING_DIRECTORY "${WORK_DIR}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "importing motid from ${site} failed (${rc}):\n${out}\n${err}")
endif()
string(REPLACE "\n" ";" lines "${out}")
list(GET lines 0 version)
list(GET lines 1 file)
list(GET lines 2 nv)
if(NOT version STREQUAL EXPECTED_VERSION OR NOT file MATCHES "^${site}/motid/" OR NOT nv STREQUAL 3)
  message(FATAL_ERROR "unexpected output of the installed package:\n${out}")
endif()
message(STATUS "motid ${version} imported from ${file}")
