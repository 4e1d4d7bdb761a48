find_package(Ceres REQUIRED)
find_path(MOTID_TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(MOTID_TINYXML_LIBRARY tinyxml REQUIRED)

motid_add_library(dynamics
  SOURCES src/external_loads.cc src/inverse_dynamics_setup.cc src/plate_loads.cc src/run_dynamics.cc src/dynamics_report.cc src/trial_dynamics.cc
          src/dynamics_summary.cc
          src/xml_util.cc src/residual_reduction.cc src/residual_reduction_report.cc
          src/trial_segments.cc
  PUBLIC_DEPS motid::cmtm motid::io motid::ident motid::bspline
  PRIVATE_DEPS ${MOTID_TINYXML_LIBRARY} Ceres::ceres)
target_include_directories(motid_dynamics SYSTEM PRIVATE ${MOTID_TINYXML_INCLUDE_DIR})

if(MOTID_BUILD_TESTS)
  motid_add_test(dynamics_test
    SOURCES tests/trial_dynamics_test.cc tests/opensim_id_test.cc tests/plate_loads_test.cc
            tests/dynamics_report_test.cc tests/residual_reduction_test.cc tests/trial_segments_test.cc
    DEPS motid::dynamics motid::test_support)
endif()
