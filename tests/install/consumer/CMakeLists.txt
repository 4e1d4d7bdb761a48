# A project outside the motid tree that uses an installed motid through find_package.
cmake_minimum_required(VERSION 3.22)
project(motid_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(motid 0.1 REQUIRED)
message(STATUS "motid ${motid_VERSION} from ${motid_DIR}")
if(DEFINED MOTID_EXPECTED_PREFIX)
  cmake_path(IS_PREFIX MOTID_EXPECTED_PREFIX "${motid_DIR}" NORMALIZE from_prefix)
  if(NOT from_prefix)
    message(FATAL_ERROR "motid was found in ${motid_DIR}, not under ${MOTID_EXPECTED_PREFIX}")
  endif()
endif()

add_executable(motid_consumer main.cc)
target_link_libraries(motid_consumer PRIVATE motid::cmtm)
