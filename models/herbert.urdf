<?xml version="1.0"?>
<!-- Herbert, the can-collecting robot of Connell, MIT AI-TR 1151 (1989).
     Written by models/tools/make_herbert_urdf.py from herbert_dims.py: edit those, not this file.
     Frames: x forward, y left, z up; origin on the floor at the base's centre. -->
<robot name="herbert" xmlns:herbert="https://herbert-sim.invalid/urdf">
  <link name="base_link">
    <inertial><origin xyz="0 0 0.6146"/><mass value="40"/>
      <inertia ixx="5.39646" iyy="5.39646" izz="1.04516" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/base.obj"/></geometry></visual>
    <collision><origin xyz="0 0 0.6146" rpy="0 0 0"/><geometry><cylinder radius="0.2286" length="1.2092"/></geometry></collision>
  </link>
  <link name="upper_arm">
    <inertial><origin xyz="0.3 0 0"/><mass value="1.6"/>
      <inertia ixx="0.000333333" iyy="0.0482133" izz="0.04812" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/upper_arm.obj"/></geometry></visual>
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
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/rod_upper.obj"/></geometry></visual>
    <collision><origin xyz="0.3 0 0" rpy="0 1.57079633 0"/><geometry><cylinder radius="0.006" length="0.6"/></geometry></collision>
  </link>
  <joint name="rod_upper_pivot" type="revolute">
    <parent link="base_link"/><child link="rod_upper"/>
    <origin xyz="0.16 0 1.06928203" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.698132" upper="1.64061" effort="0" velocity="10"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <link name="elbow_bracket">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/>
      <inertia ixx="0.00034" iyy="0.0005" izz="0.00034" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/elbow_bracket.obj"/></geometry></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.1 0.06 0.1"/></geometry></collision>
  </link>
  <joint name="elbow_bracket_pivot" type="revolute">
    <parent link="upper_arm"/><child link="elbow_bracket"/>
    <origin xyz="0.6 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.64061" upper="0.698132" effort="0" velocity="10"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <link name="forearm">
    <inertial><origin xyz="0.3 0 0"/><mass value="1.2"/>
      <inertia ixx="0.00025" iyy="0.03616" izz="0.03609" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/forearm.obj"/></geometry></visual>
    <collision><origin xyz="0.3 0 0"/><geometry><box size="0.6 0.03 0.04"/></geometry></collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="elbow_bracket"/><child link="forearm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.49582" upper="-0.506145" effort="40" velocity="0.3"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="rod_fore">
    <inertial><origin xyz="0.3 0 0"/><mass value="0.2"/>
      <inertia ixx="3.6e-06" iyy="0.0060018" izz="0.0060018" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/rod_fore.obj"/></geometry></visual>
    <collision><origin xyz="0.3 0 0" rpy="0 1.57079633 0"/><geometry><cylinder radius="0.006" length="0.6"/></geometry></collision>
  </link>
  <joint name="rod_fore_pivot" type="revolute">
    <parent link="elbow_bracket"/><child link="rod_fore"/>
    <origin xyz="0.06 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.49582" upper="-0.506145" effort="0" velocity="10"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <link name="hand">
    <inertial><origin xyz="0 0 -0.02"/><mass value="0.5"/>
      <inertia ixx="0.000854167" iyy="0.000454167" izz="0.00123333" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/hand.obj"/></geometry></visual>
    <collision><origin xyz="0 0 -0.02"/><geometry><box size="0.1 0.14 0.03"/></geometry></collision>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="forearm"/><child link="hand"/>
    <origin xyz="0.6 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.506145" upper="2.49582" effort="0" velocity="10"/>
    <dynamics damping="0.01" friction="0"/>
  </joint>
  <link name="finger_assembly">
    <inertial><origin xyz="-0.05 0 -0.0125"/><mass value="0.25"/>
      <inertia ixx="0.000416667" iyy="8.33333e-05" izz="0.000483333" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/finger_assembly.obj"/></geometry></visual>
    <collision><origin xyz="-0.05 0 -0.0125"/><geometry><box size="0.06 0.14 0.02"/></geometry></collision>
  </link>
  <joint name="wrist_pivot" type="revolute">
    <parent link="hand"/><child link="finger_assembly"/>
    <origin xyz="0.05 0 -0.035" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.15" effort="0" velocity="10"/>
    <dynamics damping="0.002" friction="0"/>
  </joint>
  <link name="jaw_left">
    <contact><lateral_friction value="1.2"/><spinning_friction value="0.002"/><friction_anchor/></contact>
    <inertial><origin xyz="0 0.006 -0.0381"/><mass value="0.1"/>
      <inertia ixx="4.9587e-05" iyy="6.92203e-05" izz="2.20333e-05" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/jaw.obj"/></geometry></visual>
    <collision><origin xyz="0 0.006 -0.0381"/><geometry><box size="0.05 0.012 0.0762"/></geometry></collision>
  </link>
  <joint name="jaw_left" type="prismatic">
    <parent link="finger_assembly"/><child link="jaw_left"/>
    <origin xyz="-0.05 0 -0.025" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.053975" effort="44" velocity="0.0381"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="tip_switch_left_front"/>
  <joint name="tip_switch_left_front_mount" type="fixed">
    <parent link="jaw_left"/><child link="tip_switch_left_front"/>
    <origin xyz="0.019 0.006 -0.0762" rpy="0 1.57079633 0"/>
  </joint>
  <link name="tip_switch_left_back"/>
  <joint name="tip_switch_left_back_mount" type="fixed">
    <parent link="jaw_left"/><child link="tip_switch_left_back"/>
    <origin xyz="-0.019 0.006 -0.0762" rpy="0 1.57079633 0"/>
  </joint>
  <link name="jaw_right">
    <contact><lateral_friction value="1.2"/><spinning_friction value="0.002"/><friction_anchor/></contact>
    <inertial><origin xyz="0 -0.006 -0.0381"/><mass value="0.1"/>
      <inertia ixx="4.9587e-05" iyy="6.92203e-05" izz="2.20333e-05" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 3.14159265"/><geometry><mesh filename="meshes/jaw.obj"/></geometry></visual>
    <collision><origin xyz="0 -0.006 -0.0381"/><geometry><box size="0.05 0.012 0.0762"/></geometry></collision>
  </link>
  <joint name="jaw_right" type="prismatic">
    <parent link="finger_assembly"/><child link="jaw_right"/>
    <origin xyz="-0.05 0 -0.025" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.053975" effort="44" velocity="0.0381"/>
    <mimic joint="jaw_left" multiplier="1" offset="0"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="tip_switch_right_front"/>
  <joint name="tip_switch_right_front_mount" type="fixed">
    <parent link="jaw_right"/><child link="tip_switch_right_front"/>
    <origin xyz="0.019 -0.006 -0.0762" rpy="0 1.57079633 0"/>
  </joint>
  <link name="tip_switch_right_back"/>
  <joint name="tip_switch_right_back_mount" type="fixed">
    <parent link="jaw_right"/><child link="tip_switch_right_back"/>
    <origin xyz="-0.019 -0.006 -0.0762" rpy="0 1.57079633 0"/>
  </joint>
  <herbert:loop_closure name="upper_parallelogram" link_a="rod_upper" point_a="0.6 0 0" link_b="elbow_bracket" point_b="-0.04 0 0.0692820323"/>
  <herbert:loop_closure name="fore_parallelogram" link_a="rod_fore" point_a="0.6 0 0" link_b="hand" point_b="0.06 0 0"/>
  <link name="finger_beam"/>
  <joint name="finger_beam_mount" type="fixed">
    <parent link="finger_assembly"/><child link="finger_beam"/>
    <origin xyz="-0.075 0 -0.0758" rpy="0 0 1.57079633"/>
  </joint>
  <link name="hand_ir_left"/>
  <joint name="hand_ir_left_mount" type="fixed">
    <parent link="hand"/><child link="hand_ir_left"/>
    <origin xyz="0.05 0.035 -0.0395" rpy="0 0.523598776 -0.785398163"/>
  </joint>
  <link name="hand_ir_right"/>
  <joint name="hand_ir_right_mount" type="fixed">
    <parent link="hand"/><child link="hand_ir_right"/>
    <origin xyz="0.05 -0.035 -0.0395" rpy="0 0.523598776 0.785398163"/>
  </joint>
  <link name="ir_bottom_00"/>
  <joint name="ir_bottom_00_mount" type="fixed">
    <parent link="base_link"/><child link="ir_bottom_00"/>
    <origin xyz="0.224207515 0.0445976476 0.3" rpy="0 0 0.196349541"/>
  </joint>
  <link name="ir_bottom_01"/>
  <joint name="ir_bottom_01_mount" type="fixed">
    <parent link="base_link"/><child link="ir_bottom_01"/>
    <origin xyz="0.190073953 0.127003355 0.3" rpy="0 0 0.589048623"/>
  </joint>
  <link name="ir_bottom_02"/>
  <joint name="ir_bottom_02_mount" type="fixed">
    <parent link="base_link"/><child link="ir_bottom_02"/>
    <origin xyz="0.127003355 0.190073953 0.3" rpy="0 0 0.981747704"/>
  </joint>
  <link name="ir_bottom_03"/>
  <joint name="ir_bottom_03_mount" type="fixed">
    <parent link="base_link"/><child link="ir_bottom_03"/>
    <origin xyz="0.0445976476 0.224207515 0.3" rpy="0 0 1.37444679"/>
  </joint>
  <link name="ir_bottom_04"/>
  <joint name="ir_bottom_04_mount" type="fixed">
    <parent link="base_link"/><child link="ir_bottom_04"/>
    <origin xyz="-0.0445976476 0.224207515 0.3" rpy="0 0 1.76714587"/>
  </joint>
  <link name="ir_bottom_05"/>
  <joint name="ir_bottom_05_mount" type="fixed">
    <parent link="base_link"/><child link="ir_bottom_05"/>
    <origin xyz="-0.127003355 0.190073953 0.3" rpy="0 0 2.15984495"/>
  </joint>
  <link name="ir_bottom_06"/>
  <joint name="ir_bottom_06_mount" type="fixed">
    <parent link="base_link"/><child link="ir_bottom_06"/>
    <origin xyz="-0.190073953 0.127003355 0.3" rpy="0 0 2.55254403"/>
  </joint>
  <link name="ir_bottom_07"/>
  <joint name="ir_bottom_07_mount" type="fixed">
    <parent link="base_link"/><child link="ir_bottom_07"/>
    <origin xyz="-0.224207515 0.0445976476 0.3" rpy="0 0 2.94524311"/>
  </joint>
  <link name="ir_bottom_08"/>
  <joint name="ir_bottom_08_mount" type="fixed">
    <parent link="base_link"/><child link="ir_bottom_08"/>
    <origin xyz="-0.224207515 -0.0445976476 0.3" rpy="0 0 3.33794219"/>
  </joint>
  <link name="ir_bottom_09"/>
  <joint name="ir_bottom_09_mount" type="fixed">
    <parent link="base_link"/><child link="ir_bottom_09"/>
    <origin xyz="-0.190073953 -0.127003355 0.3" rpy="0 0 3.73064128"/>
  </joint>
  <link name="ir_bottom_10"/>
  <joint name="ir_bottom_10_mount" type="fixed">
    <parent link="base_link"/><child link="ir_bottom_10"/>
    <origin xyz="-0.127003355 -0.190073953 0.3" rpy="0 0 4.12334036"/>
  </joint>
  <link name="ir_bottom_11"/>
  <joint name="ir_bottom_11_mount" type="fixed">
    <parent link="base_link"/><child link="ir_bottom_11"/>
    <origin xyz="-0.0445976476 -0.224207515 0.3" rpy="0 0 4.51603944"/>
  </joint>
  <link name="ir_bottom_12"/>
  <joint name="ir_bottom_12_mount" type="fixed">
    <parent link="base_link"/><child link="ir_bottom_12"/>
    <origin xyz="0.0445976476 -0.224207515 0.3" rpy="0 0 4.90873852"/>
  </joint>
  <link name="ir_bottom_13"/>
  <joint name="ir_bottom_13_mount" type="fixed">
    <parent link="base_link"/><child link="ir_bottom_13"/>
    <origin xyz="0.127003355 -0.190073953 0.3" rpy="0 0 5.3014376"/>
  </joint>
  <link name="ir_bottom_14"/>
  <joint name="ir_bottom_14_mount" type="fixed">
    <parent link="base_link"/><child link="ir_bottom_14"/>
    <origin xyz="0.190073953 -0.127003355 0.3" rpy="0 0 5.69413668"/>
  </joint>
  <link name="ir_bottom_15"/>
  <joint name="ir_bottom_15_mount" type="fixed">
    <parent link="base_link"/><child link="ir_bottom_15"/>
    <origin xyz="0.224207515 -0.0445976476 0.3" rpy="0 0 6.08683577"/>
  </joint>
  <link name="ir_top_00"/>
  <joint name="ir_top_00_mount" type="fixed">
    <parent link="base_link"/><child link="ir_top_00"/>
    <origin xyz="0.222868521 0.0508682855 0.95" rpy="0 0 0.224399475"/>
  </joint>
  <link name="ir_top_01"/>
  <joint name="ir_top_01_mount" type="fixed">
    <parent link="base_link"/><child link="ir_top_01"/>
    <origin xyz="0.178726677 0.142529769 0.95" rpy="0 0 0.673198426"/>
  </joint>
  <link name="ir_top_02"/>
  <joint name="ir_top_02_mount" type="fixed">
    <parent link="base_link"/><child link="ir_top_02"/>
    <origin xyz="0.0991858228 0.205961483 0.95" rpy="0 0 1.12199738"/>
  </joint>
  <link name="ir_top_03"/>
  <joint name="ir_top_03_mount" type="fixed">
    <parent link="base_link"/><child link="ir_top_03"/>
    <origin xyz="1.39977129e-17 0.2286 0.95" rpy="0 0 1.57079633"/>
  </joint>
  <link name="ir_top_04"/>
  <joint name="ir_top_04_mount" type="fixed">
    <parent link="base_link"/><child link="ir_top_04"/>
    <origin xyz="-0.0991858228 0.205961483 0.95" rpy="0 0 2.01959528"/>
  </joint>
  <link name="ir_top_05"/>
  <joint name="ir_top_05_mount" type="fixed">
    <parent link="base_link"/><child link="ir_top_05"/>
    <origin xyz="-0.178726677 0.142529769 0.95" rpy="0 0 2.46839423"/>
  </joint>
  <link name="ir_top_06"/>
  <joint name="ir_top_06_mount" type="fixed">
    <parent link="base_link"/><child link="ir_top_06"/>
    <origin xyz="-0.222868521 0.0508682855 0.95" rpy="0 0 2.91719318"/>
  </joint>
  <link name="ir_top_07"/>
  <joint name="ir_top_07_mount" type="fixed">
    <parent link="base_link"/><child link="ir_top_07"/>
    <origin xyz="-0.222868521 -0.0508682855 0.95" rpy="0 0 3.36599213"/>
  </joint>
  <link name="ir_top_08"/>
  <joint name="ir_top_08_mount" type="fixed">
    <parent link="base_link"/><child link="ir_top_08"/>
    <origin xyz="-0.178726677 -0.142529769 0.95" rpy="0 0 3.81479108"/>
  </joint>
  <link name="ir_top_09"/>
  <joint name="ir_top_09_mount" type="fixed">
    <parent link="base_link"/><child link="ir_top_09"/>
    <origin xyz="-0.0991858228 -0.205961483 0.95" rpy="0 0 4.26359003"/>
  </joint>
  <link name="ir_top_10"/>
  <joint name="ir_top_10_mount" type="fixed">
    <parent link="base_link"/><child link="ir_top_10"/>
    <origin xyz="-4.19931387e-17 -0.2286 0.95" rpy="0 0 4.71238898"/>
  </joint>
  <link name="ir_top_11"/>
  <joint name="ir_top_11_mount" type="fixed">
    <parent link="base_link"/><child link="ir_top_11"/>
    <origin xyz="0.0991858228 -0.205961483 0.95" rpy="0 0 5.16118793"/>
  </joint>
  <link name="ir_top_12"/>
  <joint name="ir_top_12_mount" type="fixed">
    <parent link="base_link"/><child link="ir_top_12"/>
    <origin xyz="0.178726677 -0.142529769 0.95" rpy="0 0 5.60998688"/>
  </joint>
  <link name="ir_top_13"/>
  <joint name="ir_top_13_mount" type="fixed">
    <parent link="base_link"/><child link="ir_top_13"/>
    <origin xyz="0.222868521 -0.0508682855 0.95" rpy="0 0 6.05878583"/>
  </joint>
  <link name="compass"/>
  <joint name="compass_mount" type="fixed">
    <parent link="base_link"/><child link="compass"/>
    <origin xyz="0 0 0.6096" rpy="0 0 0"/>
  </joint>
  <link name="laser_emitter"/>
  <joint name="laser_emitter_mount" type="fixed">
    <parent link="base_link"/><child link="laser_emitter"/>
    <origin xyz="0.2 0.12 1.44" rpy="0 0 0"/>
  </joint>
  <link name="striper_camera"/>
  <joint name="striper_camera_mount" type="fixed">
    <parent link="base_link"/><child link="striper_camera"/>
    <origin xyz="0.2 0.21 1.26" rpy="0 0.34906585 0"/>
  </joint>
</robot>
