<?xml version="1.0"?>
<!-- Broken on purpose for tests/cli: the file stops in the middle of line 42.
     Otherwise a copy of models/herbert.urdf with mesh paths made relative to this directory;
     if that model changes, refresh the copy but keep the fault on the same line. -->
<robot name="herbert" xmlns:herbert="https://herbert-sim.invalid/urdf">
  <link name="base_link">
    <inertial><origin xyz="0 0 0.6146"/><mass value="40"/>
      <inertia ixx="5.39646" iyy="5.39646" izz="1.04516" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="../../../models/meshes/base.obj"/></geometry></visual>
    <collision><origin xyz="0 0 0.6146" rpy="0 0 0"/><geometry><cylinder radius="0.2286" length="1.2092"/></geometry></collision>
  </link>
  <link name="upper_arm">
    <inertial><origin xyz="0.3 0 0"/><mass value="1.6"/>
      <inertia ixx="0.000333333" iyy="0.0482133" izz="0.04812" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="../../../models/meshes/upper_arm.obj"/></geometry></visual>
    <collision><origin xyz="0.3 0 0"/><geometry><box size="0.6 0.03 0.04"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/><child link="upper_arm"/>
    <origin xyz="0.2 0 1" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.698132" upper="1.64061" effort="80" velocity="0.3"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="rod_upper">
    <inertial><origin xyz="0.3 0 0"/><mass value="0.25"/>
      <inertia ixx="4.5e-06" iyy="0.00750225" izz="0.00750225" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="../../../models/meshes/rod_upper.obj"/></geometry></visual>
    <collision><origin xyz="0.3 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.006" length="0.6"/></geometry></collision>
  </link>
  <joint name="rod_upper_pivot" type="revolute">
    <parent link="base_link"/><child link="rod_upper"/>
    <origin xyz="0.16 0 1.06928" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.698132" upper="1.64061" effort="0" velocity="10"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <link name="elbow_bracket">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/>
      <inertia ixx="0.00034" iyy="0.0005" izz="0.00034" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="../../../models/meshes/elbow_bracket.obj"/></geometry></visual>
    <limit lower="-1.64061" upp