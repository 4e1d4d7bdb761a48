# Residual reduction on OpenSim's testGait inputs (subject01 walk1, 0.5-1.6 s; opensim-core
# Applications/ID/tests, Apache-2.0; ../shared/data/mocap/opensim-core-id-tests, read in place):
# inverse dynamics as in dynamics_subject01.yaml, then a B-spline correction of the coordinates that
# drives the pelvis residuals towards zero while the coordinates stay close. The dataset has no
# marker file, so the correction tracks the IK coordinates.
#   build/apps/motid/motid dynamics data/examples/reduce_subject01.yaml --out out/reduce_subject01
project_root: ../..
model: ../shared/data/mocap/opensim-core-id-tests/subject01.osim
coordinates: ../shared/data/mocap/opensim-core-id-tests/subject01_walk1_ik.mot
coordinates_in_degrees: yes
time: [0.5, 1.6]
lowpass_hz: 6
external_loads: ../shared/data/mocap/opensim-core-id-tests/subject01_walk1_grf.xml
reduce_residuals:
  knot_spacing_s: 0.05
  force_scale_n: 1
  moment_scale_nm: 1
  angle_scale_deg: 0.5
  translation_scale_m: 0.005
  max_iterations: 50
# Segment parameters from the pelvis (root) rows, fitted on the first half of the frames and
# judged on the second (the validation table of summary.json). On this 1.1 s trial they do not
# lower the held-out residuals on every axis, so the reduction keeps the scaled model's own
# parameters (apply: no); docs/dynamics.md has the table.
segment_parameters:
  fit_fraction: 0.5
  prior_weight: 3
  symmetric_sides: yes
  apply: no
