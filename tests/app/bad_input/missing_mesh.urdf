<!-- Bad: the collision mesh of link 'base' (line 7) names a file that does not exist. -->
<robot name="missing_mesh">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <collision>
      <geometry>
        <mesh filename="no_such_part.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
  </link>
</robot>
