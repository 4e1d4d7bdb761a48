motid_add_library(spatial
  SOURCES src/cmtm.cc src/inertia.cc src/motion.cc src/so3.cc src/transform.cc
  PUBLIC_DEPS motid::core Eigen3::Eigen)

if(MOTID_BUILD_TESTS)
  motid_add_test(spatial_test
    SOURCES tests/operators_test.cc tests/cmtm_test.cc tests/so3_test.cc
    DEPS motid::spatial)
endif()
