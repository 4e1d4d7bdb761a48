# urdfdom (with urdfdom_headers, console_bridge and TinyXML, which its API exposes) and assimp are
# private to motid_model: no public header includes them.
find_package(urdfdom REQUIRED)
find_package(urdfdom_headers REQUIRED)
find_package(console_bridge REQUIRED)
find_package(assimp REQUIRED)
find_path(MOTID_TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(MOTID_TINYXML_LIBRARY tinyxml REQUIRED)

motid_add_library(model
  SOURCES src/builders.cc src/coordinate_names.cc src/coupled_joint.cc src/joint.cc
          src/mass_properties.cc src/mesh.cc src/model.cc src/model_file.cc src/osim.cc
          src/osim_ik_setup.cc src/osim_writer.cc src/urdf.cc src/urdf_paths.cc src/urdf_writer.cc
  PUBLIC_DEPS motid::spatial
  PRIVATE_DEPS urdfdom::urdfdom_model urdfdom_headers::urdfdom_headers
               console_bridge::console_bridge assimp::assimp ${MOTID_TINYXML_LIBRARY})
target_include_directories(motid_model SYSTEM PRIVATE ${MOTID_TINYXML_INCLUDE_DIR})

if(MOTID_BUILD_TESTS)
  motid_add_test(model_test
    SOURCES tests/joint_test.cc tests/model_test.cc tests/mesh_test.cc tests/mass_properties_test.cc
    DEPS motid::model motid::test_support)
  target_compile_definitions(model_test PRIVATE MOTID_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../data")

  # URDF tests compare dynamics through motid::cmtm, which depends on motid::model.
  motid_add_test(model_urdf_test
    SOURCES tests/urdf_test.cc tests/urdf_error_test.cc tests/urdf_options_test.cc
            tests/urdf_writer_test.cc
    DEPS motid::model motid::cmtm motid::test_support)
  target_compile_definitions(model_urdf_test PRIVATE MOTID_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../data")

  # The .osim reader (forward kinematics through motid::cmtm, OpenSim tables through motid::io).
  motid_add_test(model_osim_test
    SOURCES tests/osim_test.cc
    DEPS motid::model motid::cmtm motid::io motid::test_support)
  target_compile_definitions(model_osim_test PRIVATE MOTID_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../data")

  # The bundled skeleton against an OpenSim forward kinematics of the .osim (read with TinyXML).
  motid_add_test(gait2354_model_test
    SOURCES tests/gait2354_model_test.cc
    DEPS motid::model motid::cmtm motid::io motid::test_support ${MOTID_TINYXML_LIBRARY})
  target_include_directories(gait2354_model_test SYSTEM PRIVATE ${MOTID_TINYXML_INCLUDE_DIR})
  target_compile_definitions(gait2354_model_test PRIVATE MOTID_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../data")
endif()
