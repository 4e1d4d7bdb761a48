# The generator of data/examples/synthetic_mocap (not installed).
add_executable(motid_synthesize_mocap main.cc)
target_link_libraries(motid_synthesize_mocap PRIVATE motid::calib motid::cmtm motid::io motid_build_options)
