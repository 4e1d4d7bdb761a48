find_package(Ceres REQUIRED)
find_package(TBB REQUIRED)
motid_add_library(motion
  SOURCES src/problem.cc src/term_chain.cc src/normal_equations.cc src/solver.cc
    src/continuation.cc src/optimize_motion.cc
  PUBLIC_DEPS motid::cmtm motid::bspline
  PRIVATE_DEPS Ceres::ceres TBB::tbb)

if(MOTID_BUILD_TESTS)
  motid_add_test(motion_test SOURCES tests/problem_test.cc tests/solver_test.cc
    tests/continuation_test.cc tests/optimize_motion_test.cc
    DEPS motid::motion motid::test_support)
endif()
