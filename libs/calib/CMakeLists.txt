# Skeleton calibration from markers: geometry + joint coordinates (Ceres), inverse kinematics.
find_package(Ceres REQUIRED)
find_package(TBB REQUIRED)
motid_add_library(calib
  SOURCES src/skeleton.cc src/inverse_kinematics.cc src/calibration.cc src/calibrate_subject.cc src/calibrate_summary.cc
    src/model_ik.cc
  PUBLIC_DEPS motid::model motid::io
  PRIVATE_DEPS motid::cmtm Ceres::ceres TBB::tbb)

if(MOTID_BUILD_TESTS)
  motid_add_test(calib_test SOURCES tests/skeleton_test.cc tests/calibration_test.cc
    tests/calibrate_summary_test.cc
    DEPS motid::calib motid::cmtm motid::test_support)
  target_compile_definitions(calib_test PRIVATE MOTID_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  motid_add_test(calib_model_ik_test SOURCES tests/model_ik_test.cc
    DEPS motid::calib motid::cmtm motid::test_support)
endif()
