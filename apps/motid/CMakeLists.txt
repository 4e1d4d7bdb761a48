# The motid command: one executable, one source file per subcommand.
find_package(CLI11 CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)

configure_file(version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/version.h" @ONLY)

add_executable(motid
  main.cc
  common.cc
  json_writer.cc
  eval_command.cc
  jacobian_command.cc
  convert_command.cc
  optimize_command.cc
  optimize_config.cc
  render_command.cc
  identify_command.cc
  calibrate_command.cc
  excite_command.cc)
target_include_directories(motid PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}"
                                         "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(motid PRIVATE
  motid::cmtm motid::io motid::motion motid::viz motid::ident motid::calib motid::excite
  CLI11::CLI11 yaml-cpp motid_build_options)
install(TARGETS motid RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
