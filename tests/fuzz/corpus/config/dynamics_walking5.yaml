# motid dynamics end to end on a real Vicon C3D, with no OpenSim output involved: first calibrate the
# bundled gait2354 skeleton on the walk, then its joint moments with the trial's two force plates,
# each applied to the foot whose calcaneus or toes stand on it (../shared/data/mocap/opensim-c3d-walking5,
# opensim-core, Apache-2.0; read in place):
#   build/apps/motid/motid calibrate data/examples/calibrate_walking5.yaml --out out/calibrate_walking5
#   build/apps/motid/motid dynamics data/examples/dynamics_walking5.yaml --out out/dynamics_walking5
# The time range is where every segment's markers were seen (out/calibrate_walking5/frames.csv) and
# the feet stood only on the plates: single support on plate 1, then the stance on plate 2.
project_root: ../..
model: out/calibrate_walking5/model.urdf
coordinates: out/calibrate_walking5/angles.mot
time: [2.05, 2.85]
lowpass_hz: 6
force_plates:
  file: ../shared/data/mocap/opensim-c3d-walking5/walking5.c3d
  bodies: [auto, auto]
  feet: [calcn_r, calcn_l]
