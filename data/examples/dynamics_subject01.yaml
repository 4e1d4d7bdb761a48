# motid dynamics on the inputs of OpenSim's testGait (opensim-core Applications/ID/tests, Apache-2.0;
# ../shared/data/mocap/opensim-core-id-tests, read in place): OpenSim's scaled gait2354 model, its IK
# result for walk1 and the two force plates applied to the calcanei, low-passed at 6 Hz like the setup.
#   build/apps/motid/motid dynamics data/examples/dynamics_subject01.yaml --out out/dynamics_subject01
# The same run from OpenSim's own setup file:
#   build/apps/motid/motid dynamics ../shared/data/mocap/opensim-core-id-tests/subject01_Setup_InverseDynamics.xml --out out/id
project_root: ../..
model: ../shared/data/mocap/opensim-core-id-tests/subject01.osim
coordinates: ../shared/data/mocap/opensim-core-id-tests/subject01_walk1_ik.mot
coordinates_in_degrees: yes
time: [0.5, 1.6]
lowpass_hz: 6
external_loads: ../shared/data/mocap/opensim-core-id-tests/subject01_walk1_grf.xml
