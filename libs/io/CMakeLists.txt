find_package(yaml-cpp REQUIRED)

motid_add_library(io
  SOURCES src/c3d.cc src/c3d_binary.cc src/c3d_layout.cc src/c3d_writer.cc src/convert.cc src/csv.cc
          src/force_plates.cc src/marker_file.cc src/marker_set.cc src/marker_trajectories.cc
          src/number_format.cc src/opensim_table.cc src/table_util.cc src/text_util.cc
          src/time_table.cc src/trajectory_file.cc src/trc.cc src/units.cc
  PUBLIC_DEPS motid::core motid::spatial Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp)

if(MOTID_BUILD_TESTS)
  motid_add_test(io_test
    SOURCES tests/c3d_layout_test.cc tests/c3d_reference_test.cc tests/c3d_test.cc
            tests/convert_test.cc tests/csv_test.cc tests/force_plates_test.cc tests/marker_set_test.cc
            tests/number_format_test.cc tests/opensim_table_test.cc
            tests/trajectory_file_test.cc tests/trc_test.cc tests/units_test.cc
    DEPS motid::io motid::test_support)
  # Tests of the number encodings use the private header src/c3d_binary.h.
  target_include_directories(io_test PRIVATE src)
endif()
