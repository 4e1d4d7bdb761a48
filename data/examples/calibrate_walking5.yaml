# motid calibrate on a real Vicon Nexus C3D: ../shared/data/mocap/opensim-c3d-walking5/walking5.c3d
# (opensim-core, Apache-2.0; see its README). Read in place, never copied.
#   build/apps/motid/motid calibrate data/examples/calibrate_walking5.yaml --out out/calibrate_walking5
# The trial uses Vicon's FULLBODY_2009 labels, not gait2354's: `marker_map` renames the labels
# that have a counterpart in the gait2354 marker set, and `add_markers` attaches the others to
# their segments at rough generic offsets, which the calibration then moves (marker_offsets).
# The lab is z up, like motid's world. There is no static trial: the geometry is calibrated on
# frames of the walk itself. Markers leave the capture volume at both ends of the walk and the 14
# virtual points of Nexus (joint centres, condyles, malleoli) exist only in the middle, so many
# frames have gaps; frames with too few markers on a body are listed in frames.csv.
project_root: ../..
model: data/models/gait2354.urdf
marker_set: data/models/gait2354_markers.yaml
lab_up: z
marker_map:
  RASI: R.ASIS
  LASI: L.ASIS
  RCAL: R.Heel
  LCAL: L.Heel
  RMT1: R.Toe.Med
  LMT1: L.Toe.Med
  RLFC: R.Knee.Lat
  RMFC: R.Knee.Med
  LLFC: L.Knee.Lat
  LMFC: L.Knee.Med
  RLMAL: R.Ankle.Lat
  RMMAL: R.Ankle.Med
  LLMAL: L.Ankle.Lat
  LMMAL: L.Ankle.Med
  STRN: Sternum
add_markers:                 # offsets in the OpenSim body frames: x forward, y up, z right [m]
  - {name: RPSI, link: pelvis, offset: [-0.155, 0.035, 0.045]}
  - {name: LPSI, link: pelvis, offset: [-0.155, 0.035, -0.045]}
  - {name: RTH1, link: femur_r, offset: [0.0, -0.06, 0.08]}
  - {name: RTH2, link: femur_r, offset: [0.03, -0.12, 0.07]}
  - {name: RTH3, link: femur_r, offset: [-0.02, -0.19, 0.07]}
  - {name: LTH1, link: femur_l, offset: [0.0, -0.06, -0.08]}
  - {name: LTH2, link: femur_l, offset: [0.03, -0.12, -0.07]}
  - {name: LTH3, link: femur_l, offset: [-0.02, -0.19, -0.07]}
  - {name: RTB1, link: tibia_r, offset: [0.0, -0.08, 0.06]}
  - {name: RTB2, link: tibia_r, offset: [0.03, -0.10, 0.05]}
  - {name: RTB3, link: tibia_r, offset: [-0.01, -0.26, 0.05]}
  - {name: LTB1, link: tibia_l, offset: [0.0, -0.08, -0.06]}
  - {name: LTB2, link: tibia_l, offset: [0.03, -0.10, -0.05]}
  - {name: LTB3, link: tibia_l, offset: [-0.01, -0.26, -0.05]}
  - {name: RMT2, link: calcn_r, offset: [0.17, 0.02, 0.0]}
  - {name: LMT2, link: calcn_l, offset: [0.17, 0.02, 0.0]}
  - {name: C7, link: torso, offset: [-0.07, 0.42, 0.0]}
  - {name: T10, link: torso, offset: [-0.10, 0.22, 0.0]}
  - {name: CLAV, link: torso, offset: [0.06, 0.40, 0.0]}
  - {name: RHJC, link: femur_r, offset: [0, 0, 0]}     # joint centres of Nexus: the joints' origins
  - {name: LHJC, link: femur_l, offset: [0, 0, 0]}
  - {name: RKJC, link: tibia_r, offset: [0, 0, 0]}
  - {name: LKJC, link: tibia_l, offset: [0, 0, 0]}
  - {name: RAJC, link: talus_r, offset: [0, 0, 0]}
  - {name: LAJC, link: talus_l, offset: [0, 0, 0]}
motion:
  file: ../shared/data/mocap/opensim-c3d-walking5/walking5.c3d
  calibration_frames: 30
  marker_weights: {default: 1}
coordinate_tasks:
  subtalar_angle_r: {value: 0, weight: 1000}
  subtalar_angle_l: {value: 0, weight: 1000}
  mtp_angle_r: {value: 0, weight: 1000}
  mtp_angle_l: {value: 0, weight: 1000}
geometry:
  scale:
    mode: uniform
    links: [pelvis, femur_r, femur_l, tibia_r, tibia_l, talus_r, talus_l, calcn_r, calcn_l, torso]
    lower: 0.7
    upper: 1.4
    sigma: 0.2
  marker_offsets:
    markers: all
    bound: 0.1
    sigma: 0.04
  marker_noise: 0.01
robust_loss: 0.02            # Cauchy scale [m]: a mislabelled marker does not drag the skeleton
upper_body_markers: [Sternum, C7, T10, CLAV]
ik:
  threads: 1
  chunk_frames: 64
  min_markers_per_body: 2
video:
  every: 8
  fps: 31.25                 # 250 Hz / 8: real time
calibration_iterations: 200
