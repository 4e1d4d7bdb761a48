motid_add_library(cmtm
  SOURCES src/data.cc src/external_wrenches.cc src/inverse_dynamics.cc src/jacobian_table.cc src/jacobian_terms.cc src/state_report.cc src/jacobians.cc
          src/torque_columns.cc
          src/kinematics.cc src/classical_derivatives.cc
  PUBLIC_DEPS motid::model)

if(MOTID_BUILD_TESTS)
  motid_add_test(cmtm_test
    SOURCES tests/kinematics_test.cc tests/inverse_dynamics_test.cc tests/data_model_test.cc tests/external_wrenches_test.cc
            tests/reports_test.cc
    DEPS motid::cmtm motid::test_support)
endif()
if(MOTID_BUILD_TESTS)
  motid_add_test(cmtm_kdl_test SOURCES tests/kdl_test.cc
    DEPS motid::cmtm motid::test_support motid::kdl_support)
endif()
if(MOTID_BUILD_TESTS)
  motid_add_test(cmtm_jacobians_test SOURCES tests/jacobians_test.cc tests/jacobian_kernels_test.cc tests/coupled_joint_test.cc
    DEPS motid::cmtm motid::test_support motid::autodiff_support)
endif()
