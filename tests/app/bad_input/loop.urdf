<!-- Bad: link 'rocker' is the child of two joints, an attempt to close a loop in URDF. -->
<robot name="loop">
  <link name="frame">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <link name="crank">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <link name="rocker">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="crank" type="continuous">
    <parent link="frame"/><child link="crank"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="rocker" type="continuous">
    <parent link="frame"/><child link="rocker"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="close_loop" type="continuous">
    <parent link="crank"/><child link="rocker"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 1 0"/>
  </joint>
</robot>
