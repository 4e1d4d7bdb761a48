<robot name="w">
<link name="world"/>
<link name="p"><visual><geometry><box size="1 2 3"/></geometry><material name="m"><color rgba="1 0 0 1"/></material></visual><collision><geometry><mesh filename="package://pkg/m.stl"/></geometry></collision></link>
<joint name="f" type="floating"><parent link="world"/><child link="p"/></joint>
</robot>
