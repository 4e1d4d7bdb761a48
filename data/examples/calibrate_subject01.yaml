# motid calibrate on OpenSim's subject01 gait example (../shared/data/mocap/opensim-gait2354-subject01,
# Apache-2.0 / CC BY 3.0; see its README). Read in place, never copied.
#   build/apps/motid/motid calibrate data/examples/calibrate_subject01.yaml --out out/calibrate_subject01
# The generic gait2354 skeleton is fitted to the static trial and to frames of walk1 at once
# (segment scales and marker offsets; no hand-set scale factors), then every frame of walk1
# over 0.4-1.6 s is solved with the IK weights of subject01_Setup_IK.xml (converted by
# tools/osim_ik2yaml). docs/calibration.md explains each key.
project_root: ../..          # relative to this file; the paths below are relative to it
model: data/models/gait2354.urdf
marker_set: data/models/gait2354_markers.yaml
lab_up: y                    # OpenSim's lab: y up -> motid's world (x, y, z) -> (x, -z, y)
static:
  file: ../shared/data/mocap/opensim-gait2354-subject01/subject01_static.trc
  time: [1.0, 2.0]           # the window OpenSim's Scale tool measures in
  calibration_frames: 6
  marker_weights:            # the marker placer's weights of subject01_Setup_Scale.xml
    default: 1
    R.ASIS: 1000
    L.ASIS: 1000
    V.Sacral: 1000
    R.Knee.Lat: 1000
    L.Knee.Lat: 1000
    R.Knee.Med: 1000
    L.Knee.Med: 1000
    R.Ankle.Lat: 1000
    L.Ankle.Lat: 1000
    R.Ankle.Med: 1000
    L.Ankle.Med: 1000
    R.Heel: 1000
    L.Heel: 1000
    R.Toe.Tip: 1000
    L.Toe.Tip: 1000
motion:
  file: ../shared/data/mocap/opensim-gait2354-subject01/subject01_walk1.trc
  time: [0.4, 1.6]
  calibration_frames: 24   # motion frames added to the calibration, spread over the range
  marker_weights:
    default: 0
    Sternum: 1
    R.Acromium: 0.5
    L.Acromium: 0.5
    Top.Head: 0.1
    R.ASIS: 10
    L.ASIS: 10
    V.Sacral: 10
    R.Thigh.Upper: 1
    R.Thigh.Front: 1
    R.Thigh.Rear: 1
    R.Shank.Upper: 1
    R.Shank.Front: 1
    R.Shank.Rear: 1
    R.Heel: 10
    R.Midfoot.Sup: 1
    R.Midfoot.Lat: 1
    R.Toe.Lat: 1
    R.Toe.Med: 1
    R.Toe.Tip: 10
    L.Thigh.Upper: 1
    L.Thigh.Front: 1
    L.Thigh.Rear: 1
    L.Shank.Upper: 1
    L.Shank.Front: 1
    L.Shank.Rear: 1
    L.Heel: 10
    L.Midfoot.Sup: 1
    L.Midfoot.Lat: 1
    L.Toe.Lat: 1
    L.Toe.Med: 1
    L.Toe.Tip: 10
coordinate_tasks:
  subtalar_angle_r: {value: 0, weight: 1000}
  mtp_angle_r: {value: 0, weight: 1000}
  subtalar_angle_l: {value: 0, weight: 1000}
  mtp_angle_l: {value: 0, weight: 1000}

geometry:
  scale:                     # one factor per segment, from the data
    mode: uniform
    links: [pelvis, femur_r, femur_l, tibia_r, tibia_l, talus_r, talus_l, calcn_r, calcn_l, torso]
    lower: 0.7
    upper: 1.4
    sigma: 0.2
  marker_offsets:            # every marker of the set moves, as OpenSim's marker placer does;
    - markers: all           # the anatomical landmarks less, so that they keep defining the
      bound: 0.06            # segment frames (and the joint angles' zeros)
      sigma: 0.02
    - markers: [R.ASIS, L.ASIS, V.Sacral, R.Knee.Lat, R.Knee.Med, L.Knee.Lat, L.Knee.Med,
                R.Ankle.Lat, R.Ankle.Med, L.Ankle.Lat, L.Ankle.Med, R.Heel, L.Heel, R.Toe.Tip, L.Toe.Tip]
      bound: 0.03
      sigma: 0.002
  marker_noise: 0.01
upper_body_markers: [Sternum, R.Acromium, L.Acromium, Top.Head]   # left out of the lower-body numbers
ik:
  threads: 1
  chunk_frames: 32
video:
  every: 1
  fps: 30
