<?xml version="1.0"?>
<!-- Converted by tools/osim2urdf from gait2354_simbody.osim and gait2354_Scale_MarkerSet.xml (knee hinge: zero). -->
<!-- OpenSim gait2354 model: Delp S.L., Loan J.P., Hoy M.G., Zajac F.E., Topp E.L., Rosen J.M., Thelen D.G., Anderson F.C., Seth A.; Delp et al. 1990, IEEE TBME 37:757-767. License: CC BY 3.0, http://creativecommons.org/licenses/by/3.0/ -->
<!-- World z up; the OpenSim ground frame is the placement of the root joint. docs/skeleton.md describes the mapping. -->
<robot name="gait2354">
  <link name="world"/>
  <link name="pelvis">
    <inertial>
      <origin xyz="-0.0707 0 0" rpy="0 0 0"/>
      <mass value="11.777"/>
      <inertia ixx="0.1028" ixy="0" ixz="0" iyy="0.0871" iyz="0" izz="0.0579"/>
    </inertial>
  </link>
  <joint name="ground_pelvis" type="floating">
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="world"/>
    <child link="pelvis"/>
  </joint>
  <link name="femur_r">
    <inertial>
      <origin xyz="0 -0.17 0" rpy="0 0 0"/>
      <mass value="9.3014"/>
      <inertia ixx="0.1339" ixy="0" ixz="0" iyy="0.0351" iyz="0" izz="0.1412"/>
    </inertial>
  </link>
  <link name="hip_flexion_r_link"/>
  <joint name="hip_flexion_r" type="revolute">
    <origin xyz="-0.0707 -0.0661 0.0835" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="hip_flexion_r_link"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <link name="hip_adduction_r_link"/>
  <joint name="hip_adduction_r" type="revolute">
    <parent link="hip_flexion_r_link"/>
    <child link="hip_adduction_r_link"/>
    <axis xyz="1.0 0 0"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <joint name="hip_rotation_r" type="revolute">
    <parent link="hip_adduction_r_link"/>
    <child link="femur_r"/>
    <axis xyz="0 1.0 0"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <link name="tibia_r">
    <inertial>
      <origin xyz="0 -0.1867 0" rpy="0 0 0"/>
      <mass value="3.7075"/>
      <inertia ixx="0.0504" ixy="0" ixz="0" iyy="0.0051" iyz="0" izz="0.0511"/>
    </inertial>
  </link>
  <joint name="knee_angle_r" type="revolute">
    <origin xyz="-0.004499856517536013 -0.39582069644835033 0" rpy="0 0 0"/>
    <parent link="femur_r"/>
    <child link="tibia_r"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-2.0943951" upper="0.17453293" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <link name="talus_r">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="ankle_angle_r" type="revolute">
    <origin xyz="0 -0.43 0" rpy="0 0 0"/>
    <parent link="tibia_r"/>
    <child link="talus_r"/>
    <axis xyz="-0.10501354951145875 -0.17402244919041737 0.9791263154449344"/>
    <limit lower="-1.57079633" upper="1.57079633" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <link name="calcn_r">
    <inertial>
      <origin xyz="0.1 0.03 0" rpy="0 0 0"/>
      <mass value="1.25"/>
      <inertia ixx="0.0014" ixy="0" ixz="0" iyy="0.0039" iyz="0" izz="0.0041"/>
    </inertial>
  </link>
  <joint name="subtalar_angle_r" type="revolute">
    <origin xyz="-0.04877 -0.04195 0.00792" rpy="0 0 0"/>
    <parent link="talus_r"/>
    <child link="calcn_r"/>
    <axis xyz="0.7871796068877029 0.6047474576089907 -0.12094948952179817"/>
    <limit lower="-1.57079633" upper="1.57079633" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <link name="toes_r">
    <inertial>
      <origin xyz="0.0346 0.006 -0.0175" rpy="0 0 0"/>
      <mass value="0.2166"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="mtp_angle_r" type="revolute">
    <origin xyz="0.1788 -0.002 0.00108" rpy="0 0 0"/>
    <parent link="calcn_r"/>
    <child link="toes_r"/>
    <axis xyz="-0.5809543982451424 0 0.8139361075413872"/>
    <limit lower="-1.57079633" upper="1.57079633" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <link name="femur_l">
    <inertial>
      <origin xyz="0 -0.17 0" rpy="0 0 0"/>
      <mass value="9.3014"/>
      <inertia ixx="0.1339" ixy="0" ixz="0" iyy="0.0351" iyz="0" izz="0.1412"/>
    </inertial>
  </link>
  <link name="hip_flexion_l_link"/>
  <joint name="hip_flexion_l" type="revolute">
    <origin xyz="-0.0707 -0.0661 -0.0835" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="hip_flexion_l_link"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <link name="hip_adduction_l_link"/>
  <joint name="hip_adduction_l" type="revolute">
    <parent link="hip_flexion_l_link"/>
    <child link="hip_adduction_l_link"/>
    <axis xyz="-1.0 0 0"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <joint name="hip_rotation_l" type="revolute">
    <parent link="hip_adduction_l_link"/>
    <child link="femur_l"/>
    <axis xyz="0 -1.0 0"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <link name="tibia_l">
    <inertial>
      <origin xyz="0 -0.1867 0" rpy="0 0 0"/>
      <mass value="3.7075"/>
      <inertia ixx="0.0504" ixy="0" ixz="0" iyy="0.0051" iyz="0" izz="0.0511"/>
    </inertial>
  </link>
  <joint name="knee_angle_l" type="revolute">
    <origin xyz="-0.004499856517536013 -0.39582069644835033 0" rpy="0 0 0"/>
    <parent link="femur_l"/>
    <child link="tibia_l"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-2.0943951" upper="0.17453293" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <link name="talus_l">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="ankle_angle_l" type="revolute">
    <origin xyz="0 -0.43 0" rpy="0 0 0"/>
    <parent link="tibia_l"/>
    <child link="talus_l"/>
    <axis xyz="0.10501354951145875 0.17402244919041737 0.9791263154449344"/>
    <limit lower="-1.57079633" upper="1.57079633" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <link name="calcn_l">
    <inertial>
      <origin xyz="0.1 0.03 0" rpy="0 0 0"/>
      <mass value="1.25"/>
      <inertia ixx="0.0014" ixy="0" ixz="0" iyy="0.0039" iyz="0" izz="0.0041"/>
    </inertial>
  </link>
  <joint name="subtalar_angle_l" type="revolute">
    <origin xyz="-0.04877 -0.04195 -0.00792" rpy="0 0 0"/>
    <parent link="talus_l"/>
    <child link="calcn_l"/>
    <axis xyz="-0.7871796068877029 -0.6047474576089907 -0.12094948952179817"/>
    <limit lower="-1.57079633" upper="1.57079633" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <link name="toes_l">
    <inertial>
      <origin xyz="0.0346 0.006 0.0175" rpy="0 0 0"/>
      <mass value="0.2166"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="mtp_angle_l" type="revolute">
    <origin xyz="0.1788 -0.002 -0.00108" rpy="0 0 0"/>
    <parent link="calcn_l"/>
    <child link="toes_l"/>
    <axis xyz="0.5809543982451424 0 0.8139361075413872"/>
    <limit lower="-1.57079633" upper="1.57079633" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="-0.03 0.32 0" rpy="0 0 0"/>
      <mass value="34.2366"/>
      <inertia ixx="1.4745" ixy="0" ixz="0" iyy="0.7555" iyz="0" izz="1.4314"/>
    </inertial>
  </link>
  <link name="lumbar_extension_link"/>
  <joint name="lumbar_extension" type="revolute">
    <origin xyz="-0.1007 0.0815 0" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="lumbar_extension_link"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-1.57079633" upper="1.57079633" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <link name="lumbar_bending_link"/>
  <joint name="lumbar_bending" type="revolute">
    <parent link="lumbar_extension_link"/>
    <child link="lumbar_bending_link"/>
    <axis xyz="1.0 0 0"/>
    <limit lower="-1.57079633" upper="1.57079633" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <joint name="lumbar_rotation" type="revolute">
    <parent link="lumbar_bending_link"/>
    <child link="torso"/>
    <axis xyz="0 1.0 0"/>
    <limit lower="-1.57079633" upper="1.57079633" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <motid_spherical name="hip_r" joints="hip_flexion_r hip_adduction_r hip_rotation_r"/>
  <motid_spherical name="hip_l" joints="hip_flexion_l hip_adduction_l hip_rotation_l"/>
  <motid_spherical name="back" joints="lumbar_extension lumbar_bending lumbar_rotation"/>
</robot>
