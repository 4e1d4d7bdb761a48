# motid excite on the Staubli TX40 of ../shared/data/ident/staubli_tx40_figaroh (its URDF is read
# in place, never copied): a 10 s rest-to-rest Fourier excitation, 5 harmonics of 0.1 Hz, that
# minimises the condition number of the stacked base regressor within the URDF's position,
# velocity and torque limits, FIGAROH's 20 rad/s^2, a workspace box and a self-collision distance.
#   build/apps/motid/motid excite data/examples/excite_tx40.yaml --out out/excite_tx40
project_root: ../..          # relative to this file; the paths below are relative to it
model: ../shared/data/ident/staubli_tx40_figaroh/tx40_mdh_modified.urdf
# link_6 is a 0.2 kg point mass (zero inertia tensor), which the URDF reader would reject.
urdf_zero_inertia: point_mass
parameters:                  # the columns of the regressor (as in motid identify)
  friction: [viscous, coulomb, offset]
  rotor_inertia: true
  coulomb_velocity: 0.01     # rad/s, smooth sign tanh(qd / 0.01)
trajectory:
  kind: fourier
  duration: 10               # s, one base period: q returns to the start posture
  harmonics: 5
  base_frequency_hz: 0.1
  start_position: [0, 0, 0, 0, 0, 0]
limits:                      # position, velocity and effort come from the URDF
  qdd_max: 20                # rad/s^2 (FIGAROH's ddq_lim_def)
  position_margin: 0.05      # rad inside the URDF's position range
  workspace:                 # the tool stays above the mounting plane
    - {link: tool0, lower: [-inf, -inf, 0.1]}
  distances:                 # and away from the first link (self-collision)
    - {link: tool0, other_link: link_1, min: 0.2}
criterion:
  kind: condition_number
  rate_hz: 10                # samples of the stacked regressor
solver:
  starts: 4
  seed: 1
  max_iterations: 150
  baseline: 20
  random_scale: 1.0
  penalty_rate_hz: 20
  initial_penalty: 1.0e+4
  penalty_stages: 4
  penalty_margin: 0.005      # bounds tightened inside the penalty (quantity units)
output:
  rate_hz: 100               # trajectory.csv
  check_rate_hz: 200         # the fine grid every limit is checked on
