<?xml version="1.0"?>
<!--
  Unitree A1, written for mato from the published parameters collected in robots.md (Unitree's
  public robot description; robots.md is kept beside the repository in ../shared/, not in it). SI units; every inertia is about the link's centre of mass, in the
  link frame.

  Convention (Unitree's): all link frames parallel to the trunk frame in the zero configuration
  (x forward, y left, z up); hip (abad) joint about +x, thigh and calf joints about +y; zero
  configuration = every leg straight down under its hip (it lies outside the calf limits: the
  knee cannot straighten). Positive thigh swings the foot backward, standing has thigh > 0,
  calf < 0. Leg order FR, FL, RR, RL; a1.yaml lists them as mato's FR, FL, HR, HL.

  Geometry (robots.md): hip joints at (+-0.183, +-0.047, 0) in the trunk; thigh joint
  (0, +-0.08505, 0) in the hip frame; calf joint (0, 0, -0.2) in the thigh frame; foot
  (0, 0, -0.2) in the calf frame, the centre of a 0.02 m contact sphere.

  Inertial values (robots.md table, right-side legs): used as published, mirrored by exact
  reflections: left legs y -> -y (CoM y, ixy, iyz change sign); hind hips x -> -x (CoM x, ixz and
  also ixy change sign - a reflection flips every product of inertia that contains x; robots.md
  names ixz, the published ixy is 9.4e-6). Thigh, calf and foot are the same front and hind.
  Every published inertia is physically valid (positive definite, triangle inequality), so none
  is changed. Total mass 4.713 + 4 (0.696 + 1.013 + 0.166 + 0.06) = 12.453 kg.

  Not published, chosen: rotors are not modelled (their mass is inside the published link
  masses; a1.yaml has zero armature); joint damping and friction 0.

  Joint limits (robots.md): hip +-0.803, thigh [-1.047, 4.189], calf [-2.697, -0.916] rad;
  torque 20 / 55 / 55 N m; velocity 52.4 / 28.6 / 28.6 rad/s. Operating limits in a1.yaml.
  Visuals are plain boxes and cylinders; collision geometry only for the trunk box
  (0.267 x 0.194 x 0.114) and the foot spheres.
-->
<robot name="a1">

  <material name="body"><color rgba="0.9 0.9 0.9 1"/></material>
  <material name="leg"><color rgba="0.2 0.2 0.2 1"/></material>

  <link name="trunk">
    <inertial>
      <origin xyz="0.012731 0.002186 0.000515" rpy="0 0 0"/>
      <mass value="4.713"/>
      <inertia ixx="0.01683993" ixy="8.3902e-05" ixz="0.000597679" iyy="0.056579028" iyz="2.5134e-05" izz="0.064713601"/>
    </inertial>
    <visual><geometry><box size="0.267 0.194 0.114"/></geometry><material name="body"/></visual>
    <collision><geometry><box size="0.267 0.194 0.114"/></geometry></collision>
  </link>

  <!-- ================= FR leg ================= -->
  <joint name="FR_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="FR_hip"/>
    <origin xyz="0.183 -0.047 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.803" upper="0.803" effort="20" velocity="52.4"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="FR_hip">
    <inertial>
      <origin xyz="-0.003311 -0.000635 3.1e-05" rpy="0 0 0"/>
      <mass value="0.696"/>
      <inertia ixx="0.000469246" ixy="9.409e-06" ixz="-3.42e-07" iyy="0.00080749" iyz="4.66e-07" izz="0.000552929"/>
    </inertial>
    <visual><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.046" length="0.04"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="FR_thigh_joint" type="revolute">
    <parent link="FR_hip"/>
    <child link="FR_thigh"/>
    <origin xyz="0 -0.08505 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.047" upper="4.189" effort="55" velocity="28.6"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="FR_thigh">
    <inertial>
      <origin xyz="-0.003237 0.022327 -0.027326" rpy="0 0 0"/>
      <mass value="1.013"/>
      <inertia ixx="0.005529065" ixy="-4.825e-06" ixz="0.000343869" iyy="0.005139339" iyz="-2.2448e-05" izz="0.001367788"/>
    </inertial>
    <visual><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><box size="0.03 0.034 0.2"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="FR_calf_joint" type="revolute">
    <parent link="FR_thigh"/>
    <child link="FR_calf"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.697" upper="-0.916" effort="55" velocity="28.6"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="FR_calf">
    <inertial>
      <origin xyz="0.006435 0 -0.107388" rpy="0 0 0"/>
      <mass value="0.166"/>
      <inertia ixx="0.002997972" ixy="0" ixz="-0.000141163" iyy="0.003014022" iyz="0" izz="3.2426e-05"/>
    </inertial>
    <visual><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.2"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="FR_foot_fixed" type="fixed">
    <parent link="FR_calf"/>
    <child link="FR_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
  <link name="FR_foot">  <!-- contact sphere centre -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <visual><geometry><sphere radius="0.02"/></geometry><material name="leg"/></visual>
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
  </link>

  <!-- ================= FL leg ================= -->
  <joint name="FL_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="FL_hip"/>
    <origin xyz="0.183 0.047 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.803" upper="0.803" effort="20" velocity="52.4"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="FL_hip">
    <inertial>
      <origin xyz="-0.003311 0.000635 3.1e-05" rpy="0 0 0"/>
      <mass value="0.696"/>
      <inertia ixx="0.000469246" ixy="-9.409e-06" ixz="-3.42e-07" iyy="0.00080749" iyz="-4.66e-07" izz="0.000552929"/>
    </inertial>
    <visual><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.046" length="0.04"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="FL_thigh_joint" type="revolute">
    <parent link="FL_hip"/>
    <child link="FL_thigh"/>
    <origin xyz="0 0.08505 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.047" upper="4.189" effort="55" velocity="28.6"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="FL_thigh">
    <inertial>
      <origin xyz="-0.003237 -0.022327 -0.027326" rpy="0 0 0"/>
      <mass value="1.013"/>
      <inertia ixx="0.005529065" ixy="4.825e-06" ixz="0.000343869" iyy="0.005139339" iyz="2.2448e-05" izz="0.001367788"/>
    </inertial>
    <visual><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><box size="0.03 0.034 0.2"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="FL_calf_joint" type="revolute">
    <parent link="FL_thigh"/>
    <child link="FL_calf"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.697" upper="-0.916" effort="55" velocity="28.6"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="FL_calf">
    <inertial>
      <origin xyz="0.006435 0 -0.107388" rpy="0 0 0"/>
      <mass value="0.166"/>
      <inertia ixx="0.002997972" ixy="0" ixz="-0.000141163" iyy="0.003014022" iyz="0" izz="3.2426e-05"/>
    </inertial>
    <visual><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.2"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="FL_foot_fixed" type="fixed">
    <parent link="FL_calf"/>
    <child link="FL_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
  <link name="FL_foot">  <!-- contact sphere centre -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <visual><geometry><sphere radius="0.02"/></geometry><material name="leg"/></visual>
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
  </link>

  <!-- ================= RR leg ================= -->
  <joint name="RR_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="RR_hip"/>
    <origin xyz="-0.183 -0.047 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.803" upper="0.803" effort="20" velocity="52.4"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="RR_hip">
    <inertial>
      <origin xyz="0.003311 -0.000635 3.1e-05" rpy="0 0 0"/>
      <mass value="0.696"/>
      <inertia ixx="0.000469246" ixy="-9.409e-06" ixz="3.42e-07" iyy="0.00080749" iyz="4.66e-07" izz="0.000552929"/>
    </inertial>
    <visual><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.046" length="0.04"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="RR_thigh_joint" type="revolute">
    <parent link="RR_hip"/>
    <child link="RR_thigh"/>
    <origin xyz="0 -0.08505 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.047" upper="4.189" effort="55" velocity="28.6"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="RR_thigh">
    <inertial>
      <origin xyz="-0.003237 0.022327 -0.027326" rpy="0 0 0"/>
      <mass value="1.013"/>
      <inertia ixx="0.005529065" ixy="-4.825e-06" ixz="0.000343869" iyy="0.005139339" iyz="-2.2448e-05" izz="0.001367788"/>
    </inertial>
    <visual><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><box size="0.03 0.034 0.2"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="RR_calf_joint" type="revolute">
    <parent link="RR_thigh"/>
    <child link="RR_calf"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.697" upper="-0.916" effort="55" velocity="28.6"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="RR_calf">
    <inertial>
      <origin xyz="0.006435 0 -0.107388" rpy="0 0 0"/>
      <mass value="0.166"/>
      <inertia ixx="0.002997972" ixy="0" ixz="-0.000141163" iyy="0.003014022" iyz="0" izz="3.2426e-05"/>
    </inertial>
    <visual><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.2"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="RR_foot_fixed" type="fixed">
    <parent link="RR_calf"/>
    <child link="RR_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
  <link name="RR_foot">  <!-- contact sphere centre -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <visual><geometry><sphere radius="0.02"/></geometry><material name="leg"/></visual>
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
  </link>

  <!-- ================= RL leg ================= -->
  <joint name="RL_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="RL_hip"/>
    <origin xyz="-0.183 0.047 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.803" upper="0.803" effort="20" velocity="52.4"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="RL_hip">
    <inertial>
      <origin xyz="0.003311 0.000635 3.1e-05" rpy="0 0 0"/>
      <mass value="0.696"/>
      <inertia ixx="0.000469246" ixy="9.409e-06" ixz="3.42e-07" iyy="0.00080749" iyz="-4.66e-07" izz="0.000552929"/>
    </inertial>
    <visual><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.046" length="0.04"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="RL_thigh_joint" type="revolute">
    <parent link="RL_hip"/>
    <child link="RL_thigh"/>
    <origin xyz="0 0.08505 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.047" upper="4.189" effort="55" velocity="28.6"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="RL_thigh">
    <inertial>
      <origin xyz="-0.003237 -0.022327 -0.027326" rpy="0 0 0"/>
      <mass value="1.013"/>
      <inertia ixx="0.005529065" ixy="4.825e-06" ixz="0.000343869" iyy="0.005139339" iyz="2.2448e-05" izz="0.001367788"/>
    </inertial>
    <visual><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><box size="0.03 0.034 0.2"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="RL_calf_joint" type="revolute">
    <parent link="RL_thigh"/>
    <child link="RL_calf"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.697" upper="-0.916" effort="55" velocity="28.6"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="RL_calf">
    <inertial>
      <origin xyz="0.006435 0 -0.107388" rpy="0 0 0"/>
      <mass value="0.166"/>
      <inertia ixx="0.002997972" ixy="0" ixz="-0.000141163" iyy="0.003014022" iyz="0" izz="3.2426e-05"/>
    </inertial>
    <visual><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.2"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="RL_foot_fixed" type="fixed">
    <parent link="RL_calf"/>
    <child link="RL_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
  <link name="RL_foot">  <!-- contact sphere centre -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <visual><geometry><sphere radius="0.02"/></geometry><material name="leg"/></visual>
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
  </link>

</robot>
