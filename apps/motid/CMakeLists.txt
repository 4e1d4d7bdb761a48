# The motid command: one executable; per subcommand a config file (<name>_config) and a run file
# (<name>_command) on top of the one config layer (config.h). Everything but main.cc is a static
# library so that the config layer can be unit tested (tests/apps/config_test.cc).
find_package(CLI11 CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)

configure_file(version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/version.h" @ONLY)

add_library(motid_app STATIC
  common.cc
  config.cc
  parameters_config.cc
  eval_command.cc
  jacobian_command.cc
  convert_command.cc
  optimize_command.cc
  optimize_config.cc
  render_command.cc
  identify_command.cc
  excite_config.cc
  calibrate_config.cc
  calibrate_command.cc
  excite_command.cc
  dynamics_config.cc
  dynamics_command.cc
  batch_command.cc)
target_include_directories(motid_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
                                            "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(motid_app PUBLIC
  motid::cmtm motid::io motid::motion motid::viz motid::ident motid::calib motid::excite motid::dynamics
  CLI11::CLI11 yaml-cpp PRIVATE motid_build_options)

add_executable(motid main.cc)
target_link_libraries(motid PRIVATE motid_app motid_build_options)
install(TARGETS motid RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
