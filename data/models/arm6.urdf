<?xml version="1.0"?>
<!-- A small 6-DOF arm for tests and examples: six revolute axes (the last one continuous) and a
     massless tool frame. Lengths in m, masses in kg, inertias in kg m^2 about the centre of mass,
     limits in rad, rad/s and N m. -->
<robot name="arm6">
  <material name="grey">
    <color rgba="0.6 0.6 0.6 1"/>
  </material>
  <material name="orange">
    <color rgba="1 0.5 0.1 1"/>
  </material>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.03"/>
      <mass value="4"/>
      <inertia ixx="0.00693" ixy="0" ixz="0" iyy="0.00693" iyz="0" izz="0.0072"/>
    </inertial>
    <visual name="base_shell">
      <geometry>
        <mesh filename="meshes/arm6_base.stl"/>
      </geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.025"/>
      <geometry>
        <cylinder radius="0.06" length="0.05"/>
      </geometry>
    </collision>
  </link>

  <joint name="joint1" type="revolute">
    <origin xyz="0 0 0.1"/>
    <parent link="base_link"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" effort="150" velocity="2"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.08"/>
      <mass value="3"/>
      <inertia ixx="0.012" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.006"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.075"/>
      <geometry>
        <cylinder radius="0.05" length="0.15"/>
      </geometry>
      <material name="grey"/>
    </visual>
  </link>

  <joint name="joint2" type="revolute">
    <origin xyz="0 0 0.15"/>
    <parent link="link1"/>
    <child link="link2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="150" velocity="2"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0.1 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.07" ixy="0.0005" ixz="0" iyy="0.07" iyz="0" izz="0.008"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.2"/>
      <geometry>
        <box size="0.08 0.08 0.4"/>
      </geometry>
      <material name="orange"/>
    </visual>
  </link>

  <joint name="joint3" type="revolute">
    <origin xyz="0 0 0.4"/>
    <parent link="link2"/>
    <child link="link3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="2.5"/>
  </joint>
  <link name="link3">
    <!-- The inertial frame's x axis runs along the forearm (link z). -->
    <inertial>
      <origin xyz="0.01 0 0.15" rpy="0 1.5707963267948966 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.175"/>
      <geometry>
        <box size="0.06 0.06 0.35"/>
      </geometry>
      <material name="orange"/>
    </visual>
  </link>

  <joint name="joint4" type="revolute">
    <origin xyz="0 0 0.35"/>
    <parent link="link3"/>
    <child link="link4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="30" velocity="3.5"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="1.5"/>
      <inertia ixx="0.003" ixy="0" ixz="-0.0002" iyy="0.003" iyz="0" izz="0.002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05"/>
      <geometry>
        <sphere radius="0.045"/>
      </geometry>
      <material name="grey"/>
    </visual>
  </link>

  <joint name="joint5" type="revolute">
    <origin xyz="0 0 0.1"/>
    <parent link="link4"/>
    <child link="link5"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.1" upper="2.1" effort="30" velocity="3.5"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0.2 -0.3 0.4"/>
      <mass value="1"/>
      <inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.0012" iyz="0" izz="0.001"/>
    </inertial>
  </link>

  <joint name="joint6" type="continuous">
    <origin xyz="0 0 0.08"/>
    <parent link="link5"/>
    <child link="link6"/>
    <axis xyz="0 0 1"/>
    <limit effort="20" velocity="5"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.02"/>
      <mass value="0.4"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0004"/>
    </inertial>
  </link>

  <joint name="tool_joint" type="fixed">
    <origin xyz="0 0 0.05" rpy="0 0 1.5707963267948966"/>
    <parent link="link6"/>
    <child link="tool0"/>
  </joint>
  <link name="tool0"/>
</robot>
