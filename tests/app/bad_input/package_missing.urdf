<!-- Bad: the mesh of link 'base' is in package 'no_such_package', which no folder above provides. -->
<robot name="package_missing">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <visual>
      <geometry><mesh filename="package://no_such_package/meshes/base.stl"/></geometry>
    </visual>
  </link>
</robot>
