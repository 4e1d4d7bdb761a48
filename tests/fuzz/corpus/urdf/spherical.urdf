<robot name="s">
<link name="a"/><link name="x"/><link name="y"/><link name="b"><inertial><mass value="0.2"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>
<joint name="j1" type="continuous"><parent link="a"/><child link="x"/><axis xyz="1 0 0"/></joint>
<joint name="j2" type="continuous"><parent link="x"/><child link="y"/><axis xyz="0 1 0"/></joint>
<joint name="j3" type="continuous"><parent link="y"/><child link="b"/><axis xyz="0 0 1"/></joint>
<motid_spherical name="ball" joints="j1 j2 j3"/>
</robot>
