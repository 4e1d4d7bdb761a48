# motid calibrate, IK only, on OpenSim's scaled subject01 model (../shared/data/mocap/
# opensim-gait2354-subject01, Apache-2.0 / CC BY 3.0; see its README). Read in place, never copied.
#   build/apps/motid/motid calibrate data/examples/ik_subject01_osim.yaml --out out/ik_subject01_osim
# The model is taken as it is (scaled, markers placed by OpenSim); every frame of walk1 over
# 0.4-1.6 s is solved with the marker weights and coordinate tasks of subject01_Setup_IK.xml,
# read directly. DIR/angles.mot is written as OpenSim writes it (degrees, OpenSim's coordinate
# names), comparable with reference/subject01_walk1_ik.mot. docs/calibration.md explains each key.
project_root: ../..          # relative to this file; the paths below are relative to it
model: ../shared/data/mocap/opensim-gait2354-subject01/reference/subject01_simbody.osim
ik_setup: ../shared/data/mocap/opensim-gait2354-subject01/subject01_Setup_IK.xml
motion:
  file: ../shared/data/mocap/opensim-gait2354-subject01/subject01_walk1.trc
  time: [0.4, 1.6]           # the setup's time_range, stated here for the reader
upper_body_markers: [Sternum, R.Acromium, L.Acromium, Top.Head]   # left out of the lower-body numbers
