# motid excite on a 7-DOF arm, the Franka Emika Panda of data/models/panda_mdh.urdf, in the form of
# the excitation of Gaz et al. (RA-L 2019): 5 harmonics of 0.075 Hz over 20 s, from their q0, within
# their limits (position with a 5 degree margin, velocity minus 10 deg/s, their accelerations) and
# the URDF's efforts. Their coefficients were drawn at random until the limits held, and the
# stacked regressor of that run had a condition number of 121.88
# (../shared/data/ident/panda_gaz2019_GPL3/README.md).
#   build/apps/motid/motid excite data/examples/excite_arm7.yaml --out out/excite_arm7
project_root: ../..
model: data/models/panda_mdh.urdf
parameters:
  friction: [viscous, coulomb, offset]   # the paper's linear friction model
  rotor_inertia: false
  coulomb_velocity: 0.01
trajectory:
  kind: fourier
  duration: 20
  harmonics: 5
  base_frequency_hz: 0.075
  start_position: [-0.5850, -0.1744, -0.3373, -1.8767, -1.0631, 1.7917, -0.7284]
limits:
  q_lower: [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]
  q_upper: [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]
  qd_max: [2.0005, 2.0005, 2.0005, 2.0005, 2.4355, 2.4355, 2.4355]   # [2.175 x4, 2.61 x3] - 10 deg/s
  qdd_max: [15, 7.5, 10, 12.5, 15, 20, 20]
  workspace:                 # the flange stays above the table
    - {link: panda_flange, lower: [-inf, -inf, 0.15]}
  distances:                 # and away from the shoulder (self-collision)
    - {link: panda_flange, other_link: panda_link1, min: 0.25}
criterion:
  kind: condition_number
  rate_hz: 10
solver:
  starts: 4
  seed: 1
  max_iterations: 150
  baseline: 20
  random_scale: 1.0
  initial_penalty: 1.0e+4
  penalty_stages: 4
  penalty_margin: 0.005
  penalty_rate_hz: 20
output:
  rate_hz: 100
  check_rate_hz: 200
