<!-- Bad: joint 'free' (line 9) is of type floating, which tilth does not support. -->
<robot name="floating">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <link name="body">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="free" type="floating">
    <parent link="base"/><child link="body"/>
  </joint>
</robot>
