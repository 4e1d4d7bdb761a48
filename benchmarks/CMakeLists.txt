# Google Benchmark programs (off the test path). They use the test-support helpers (random states,
# the KDL chain conversion and the Jet-typed reference recursion), so they need MOTID_BUILD_TESTS.
motid_add_benchmark(dynamics_benchmark SOURCES dynamics_benchmark.cc
  DEPS motid::cmtm motid::test_support motid::kdl_support)
motid_add_benchmark(jacobians_benchmark SOURCES jacobians_benchmark.cc
  DEPS motid::cmtm motid::ident motid::test_support motid::kdl_support motid::autodiff_support)
if(TARGET motid_viz)
  find_package(yaml-cpp REQUIRED)
  add_executable(jacobians_report jacobians_report.cc)
  target_link_libraries(jacobians_report PRIVATE motid::viz yaml-cpp motid_build_options)
endif()
motid_add_benchmark(motion_benchmark SOURCES motion_benchmark.cc DEPS motid::motion)
motid_add_benchmark(excite_benchmark SOURCES excite_benchmark.cc DEPS motid::excite)
motid_add_benchmark(trial_dynamics_benchmark SOURCES trial_dynamics_benchmark.cc DEPS motid::dynamics)
motid_add_benchmark(residual_reduction_benchmark SOURCES residual_reduction_benchmark.cc DEPS motid::dynamics)
