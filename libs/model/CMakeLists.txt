motid_add_library(model
  SOURCES src/builders.cc src/joint.cc src/model.cc
  PUBLIC_DEPS motid::spatial)

if(MOTID_BUILD_TESTS)
  motid_add_test(model_test
    SOURCES tests/joint_test.cc tests/model_test.cc
    DEPS motid::model motid::test_support)
endif()
