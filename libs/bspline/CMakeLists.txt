motid_add_library(bspline
  SOURCES src/joint_trajectory.cc src/bspline_trajectory.cc src/fourier_trajectory.cc
          src/trajectory_grid.cc
  PUBLIC_DEPS motid::core motid::spatial)

if(MOTID_BUILD_TESTS)
  motid_add_test(bspline_test
    SOURCES tests/bspline_test.cc tests/fourier_test.cc tests/trajectory_grid_test.cc
    DEPS motid::bspline motid::test_support)
endif()
