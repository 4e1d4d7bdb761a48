find_package(Ceres REQUIRED)
find_package(TBB REQUIRED)
motid_add_library(excite
  SOURCES src/criterion.cc src/design.cc src/design_excitation.cc src/excite_summary.cc
  PUBLIC_DEPS motid::ident motid::motion motid::bspline
  PRIVATE_DEPS Ceres::ceres TBB::tbb)

if(MOTID_BUILD_TESTS)
  motid_add_test(excite_test SOURCES tests/criterion_test.cc tests/design_test.cc tests/design_excitation_test.cc
    DEPS motid::excite motid::test_support)
endif()
