# The generator of data/examples/synthetic_mocap (not installed), and its simulated motion capture
# as a library that the app tests share.
add_library(motid_simulated_mocap STATIC simulated_mocap.cc)
target_include_directories(motid_simulated_mocap PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(motid_simulated_mocap PUBLIC motid::cmtm motid::io PRIVATE motid_build_options)

add_executable(motid_synthesize_mocap main.cc)
target_link_libraries(motid_synthesize_mocap PRIVATE motid_simulated_mocap motid::calib motid::cmtm
                      motid::io motid_build_options)
