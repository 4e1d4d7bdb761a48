# A template of `motid calibrate` for data/examples/batch_calibrate_synthetic.yaml: the synthesised
# session of data/examples/calibrate_synthetic.yaml (the bundled gait2354 skeleton, segments 3-7 %
# off, markers up to 1 cm off, 1 mm noise), calibrated on ${static_frames} static and
# ${motion_frames} walking frames with a scale prior of sigma ${scale_sigma} and marker offsets
# bounded by ${offset_bound} m. motid batch fills in these values from each trial's substitutions.
project_root: ../..          # relative to this template; the paths below are relative to it
model: data/models/gait2354.urdf
marker_set: data/models/gait2354_markers.yaml
lab_up: y
static:
  file: data/examples/synthetic_mocap/static.trc
  calibration_frames: ${static_frames}
motion:
  file: data/examples/synthetic_mocap/walk.trc
  calibration_frames: ${motion_frames}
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
    sigma: ${scale_sigma}
  marker_offsets:
    - markers: all
      bound: ${offset_bound}
      sigma: 0.01
  marker_noise: 0.001
upper_body_markers: [Sternum, R.Acromium, L.Acromium, Top.Head]
ik:
  threads: 1                 # one trial per worker process: the batch parallelises over trials
