<?xml version="1.0"?>
<!-- A small floating-base tree exercising every joint type the loader supports: a revolute
     joint about a general axis, a continuous joint, a prismatic joint along -z, a revolute
     joint about y, rotated joint and inertial origins, a massive link behind a fixed joint and
     a massless marker frame. Joint names are deliberately NOT in document order
     (document order: zeta, alpha, beta, gamma). -->
<robot name="tree">
  <link name="base">
    <inertial>
      <origin xyz="0.01 0.02 -0.01" rpy="0.1 0.2 0.3"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.0015" izz="0.04"/>
    </inertial>
  </link>
  <joint name="zeta" type="revolute">
    <parent link="base"/>
    <child link="arm1"/>
    <origin xyz="0.1 0.05 0.0" rpy="0.3 -0.2 0.1"/>
    <axis xyz="0.6 0.8 0"/>
    <limit lower="-2.0" upper="2.0" effort="10" velocity="5"/>
  </joint>
  <link name="arm1">
    <inertial>
      <origin xyz="0.0 0.0 -0.1" rpy="0 0.4 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.004" ixy="0.0001" ixz="0.0" iyy="0.005" iyz="-0.0002" izz="0.002"/>
    </inertial>
  </link>
  <joint name="alpha" type="continuous">
    <parent link="arm1"/>
    <child link="arm2"/>
    <origin xyz="0.0 0.0 -0.2" rpy="0 0 0.5"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="arm2">
    <inertial>
      <origin xyz="0.02 0.0 -0.05" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.002" ixy="0.0" ixz="0.0001" iyy="0.0025" iyz="0.0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="arm2_tip_fixed" type="fixed">
    <parent link="arm2"/>
    <child link="tip"/>
    <origin xyz="0.0 0.01 -0.15" rpy="0.2 0 0"/>
  </joint>
  <link name="tip">
    <inertial>
      <origin xyz="0.0 0.0 -0.01" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.0001" ixy="0.0" ixz="0.0" iyy="0.00012" iyz="0.0" izz="0.00008"/>
    </inertial>
  </link>
  <joint name="beta" type="prismatic">
    <parent link="base"/>
    <child link="slider"/>
    <origin xyz="-0.1 0.0 0.02" rpy="0 0 0.7"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.1" upper="0.1" effort="50" velocity="1"/>
  </joint>
  <link name="slider">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.001" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.0015"/>
    </inertial>
  </link>
  <joint name="gamma" type="revolute">
    <parent link="slider"/>
    <child link="paddle"/>
    <origin xyz="0.0 -0.05 -0.05" rpy="-0.3 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.5" effort="5" velocity="8"/>
  </joint>
  <link name="paddle">
    <inertial>
      <origin xyz="0.03 0.0 -0.04" rpy="0.1 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0006" ixy="0.00005" ixz="0.0" iyy="0.0005" iyz="0.0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="marker_fixed" type="fixed">
    <parent link="paddle"/>
    <child link="marker"/>
    <origin xyz="0.05 0.0 -0.08" rpy="0 0.3 0"/>
  </joint>
  <link name="marker"/>
</robot>
