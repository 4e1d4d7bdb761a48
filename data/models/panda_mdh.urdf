<?xml version="1.0"?>
<!-- Franka Emika Panda arm for inertial identification. Kinematics from the modified DH table
     (Craig) of Gaz et al., RA-L 2019 (Franka's published kinematics): each joint origin is
     Rot_x(alpha_{j-1}) Trans_x(a_{j-1}) Trans_z(d_j), so xyz = (a, -sin(alpha) d, cos(alpha) d),
     rpy = (alpha, 0, 0), and the joint turns about z.
     Inertials: the masses are the feasible set p-hat retrieved in that paper (supplement); the
     centre of each link's mass is put at its frame origin and its inertia is that of a uniform
     0.1 m sphere, 0.004 m kg m^2. These are a rough start for identification, not a model. -->
<robot name="panda_mdh">
  <link name="panda_link0"/>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/><child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link1">
    <inertial><mass value="4.970684"/><origin xyz="0 0 0"/>
      <inertia ixx="0.019882736" ixy="0" ixz="0" iyy="0.019882736" iyz="0" izz="0.019882736"/></inertial>
  </link>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/><child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link2">
    <inertial><mass value="0.646926"/><origin xyz="0 0 0"/>
      <inertia ixx="0.002587704" ixy="0" ixz="0" iyy="0.002587704" iyz="0" izz="0.002587704"/></inertial>
  </link>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/><child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link3">
    <inertial><mass value="3.228604"/><origin xyz="0 0 0"/>
      <inertia ixx="0.012914416" ixy="0" ixz="0" iyy="0.012914416" iyz="0" izz="0.012914416"/></inertial>
  </link>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/><child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link4">
    <inertial><mass value="3.587895"/><origin xyz="0 0 0"/>
      <inertia ixx="0.01435158" ixy="0" ixz="0" iyy="0.01435158" iyz="0" izz="0.01435158"/></inertial>
  </link>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/><child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link5">
    <inertial><mass value="1.225946"/><origin xyz="0 0 0"/>
      <inertia ixx="0.004903784" ixy="0" ixz="0" iyy="0.004903784" iyz="0" izz="0.004903784"/></inertial>
  </link>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/><child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link6">
    <inertial><mass value="1.666555"/><origin xyz="0 0 0"/>
      <inertia ixx="0.00666622" ixy="0" ixz="0" iyy="0.00666622" iyz="0" izz="0.00666622"/></inertial>
  </link>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/><child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link7">
    <inertial><mass value="0.735522"/><origin xyz="0 0 0"/>
      <inertia ixx="0.002942088" ixy="0" ixz="0" iyy="0.002942088" iyz="0" izz="0.002942088"/></inertial>
  </link>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/><child link="panda_flange"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="panda_flange"/>
</robot>
