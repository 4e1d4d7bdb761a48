# motid calibrate on a synthesised session of the bundled skeleton (data/examples/synthetic_mocap,
# made by tools/synthesize_mocap: a subject with segments 3-7 % off the generic gait2354, markers
# up to 1 cm off their nominal places, 1 mm noise, gaps). The demo runs it when the real subject01
# data (../shared) are absent:
#   build/apps/motid/motid calibrate data/examples/calibrate_synthetic.yaml --out out/calibrate_synthetic
# The true scale factors are pelvis 1.04, femur_r 1.07, femur_l 1.06, tibia_r/l 1.05, torso 0.97.
project_root: ../..          # relative to this file; the paths below are relative to it
model: data/models/gait2354.urdf
marker_set: data/models/gait2354_markers.yaml
lab_up: y
static:
  file: data/examples/synthetic_mocap/static.trc
  calibration_frames: 5
motion:
  file: data/examples/synthetic_mocap/walk.trc
  calibration_frames: 15
coordinate_tasks:
  subtalar_angle_r: {value: 0, weight: 1000}
  mtp_angle_r: {value: 0, weight: 1000}
  subtalar_angle_l: {value: 0, weight: 1000}
  mtp_angle_l: {value: 0, weight: 1000}
geometry:
  scale:
    mode: uniform
    links: [pelvis, femur_r, femur_l, tibia_r, tibia_l, torso]
    lower: 0.7
    upper: 1.4
    sigma: 0.2
  marker_offsets:
    - markers: all
      bound: 0.03
      sigma: 0.01
  marker_noise: 0.001
upper_body_markers: [Sternum, R.Acromium, L.Acromium, Top.Head]
ik:
  threads: 1
video:
  every: 1
  fps: 30
