find_package(Ceres REQUIRED)
motid_add_library(ident
  SOURCES src/regressor.cc src/base_parameters.cc src/estimation.cc src/consistent.cc
          src/floating_base.cc src/identify_from_logs.cc src/identify_report.cc src/joint_log_files.cc src/signal.cc
          src/natural_spline.cc src/coordinate_filter.cc src/identify_summary.cc
          src/segment_identification.cc src/consistent_convex.cc
  PUBLIC_DEPS motid::cmtm
  PRIVATE_DEPS Ceres::ceres motid::io)

if(MOTID_BUILD_TESTS)
  motid_add_test(ident_test
    SOURCES tests/regressor_test.cc tests/base_parameters_test.cc tests/estimation_test.cc
            tests/consistent_test.cc tests/floating_base_test.cc tests/signal_test.cc tests/natural_spline_test.cc
            tests/identify_report_test.cc tests/segment_identification_test.cc
            tests/consistent_convex_test.cc
    DEPS motid::ident motid::test_support motid::autodiff_support)
endif()
