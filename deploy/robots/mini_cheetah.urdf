<?xml version="1.0"?>
<!--
  MIT Mini Cheetah, written for mato from the published parameters collected in
  robots.md (the robot's own controller model, Katz et al. ICRA 2019; robots.md is kept beside
  the repository in ../shared/, not in it). SI units; every
  inertia is about the link's centre of mass, in the link frame.

  Convention (the robot software's own, so the spine sign/offset table in
  mini_cheetah.yaml applies unchanged):
    * every link frame is parallel to the trunk frame in the zero configuration
      (x forward, y left, z up); the robot's own model rotates its hip and knee frames by
      pi about z instead - we keep trunk-aligned frames and rotate the published
      thigh/shank values into them (R = Rz(pi): ixz and iyz change sign, ixy does not);
    * abad turns about +x, hip and knee about -y (= +y of the robot's rotated frames);
    * zero configuration: every leg straight down under its hip; positive hip swings the
      foot forward, positive knee bends the knee backward (standing: hip < 0, knee > 0).
  Leg order FR, FL, HR, HL. Left legs mirror every y offset (and ixy, iyz) of the right.

  Geometry (robots.md): abad joints at (+-0.19, +-0.049, 0) in the trunk; hip joints
  (0, +-0.062, 0) in the abad frame; knee (0, 0, -0.209) in the thigh frame; foot point
  (0, +-0.004 outward, -0.195) in the shank frame.

  Links (published values, trunk-aligned axes):
    trunk  3.3 kg, CoM at the origin, diag(0.011253, 0.036203, 0.042673).
    abad   0.54 kg, CoM (0, +-0.036, 0) outward, [381 58 0.45; 58 560 0.95; 0.45 0.95 444]e-6
           for the left legs (the table's frame is trunk-aligned); right legs mirrored in y.
    thigh  0.634 kg, CoM (0, -+0.016, -0.02): 0.016 INWARD of the hip joint on both sides
           (the table's (0, 0.016, -0.02) is in the pi-rotated frame of the left legs).
    shank  0.064 kg, CoM (0, 0, -0.061), diag(245, 248, 6)e-6 (long axis z).
    foot   massless frame at the foot point (fixed joint), centre of the contact sphere;
           mini_cheetah.yaml gives its radius.

  THIGH INERTIA REPAIR. The published thigh inertia (rotated into the link frame:
  [1983 245 -13; 245 2103 -1.5; -13 -1.5 408]e-6 for the left legs) has principal moments
  407.9, 1790.8, 2295.3 e-6: 407.9 + 1790.8 < 2295.3, which
  no mass distribution can have (it needs a negative second moment, -48.3e-6 kg m^2,
  along the axis of the largest moment). Minimal repair, chosen so that the dominant hip-pitch
  and abad-roll inertias are untouched: keep the principal axes and the two larger moments,
  raise the smallest (the thigh's long-axis moment, axis within 0.5 deg of z) from
  407.9e-6 to 546.7e-6 (+138.8e-6), which gives the thinnest direction the second
  moment of a uniform 0.02 m thick slab of the same mass (m t^2/12 = 21.13e-6 kg m^2), so the
  triangle inequality holds with that margin (546.7 + 1790.8 = 2337.6 > 2295.3).
  Result (left legs): izz 408 -> 546.83e-6, ixz -13 -> -11.85e-6,
  iyz -1.5 -> -1.54e-6, ixx/ixy/iyy unchanged to 0.01e-6.

  ROTORS (one per joint, mass 0.055 kg, inertia diag(33, 33, 63)e-6 about the spin axis).
  Each rotor is a separate massive link on a fixed joint to the link that carries its stator,
  so it adds to that link's mass and inertia (loaders merge fixed-jointed links):
    abad rotor on the trunk at (+-0.125, +-0.049, 0), spin axis x (robots.md location);
    hip rotor on the abad link at (0, +-0.04, 0), spin axis y (robots.md location);
    knee rotor on the thigh at the hip joint origin (0, 0, 0), spin axis y - its location is
      not published: the knee motor sits coaxial with the hip motor and is carried by the
      thigh (the spine reads the knee relative to the thigh, so its stator turns with it).
  The extra inertia from the rotor spinning gear times faster than its joint is the armature
  gear^2 * 63e-6 in mini_cheetah.yaml (abad/hip 6^2 -> 0.002268, knee 9.33^2 -> 0.005484);
  the small gyroscopic cross term gear * 63e-6 * (carrier rate about the spin axis) is
  neglected, as in every armature model.
  Total mass: 3.3 + 4 (0.54 + 0.634 + 0.064) + 12 * 0.055 = 8.912 kg (robots.md: about 8.9).

  Joint limits (hard limits here; operating limits, inside these, in mini_cheetah.yaml):
    abad +-1.5 rad and hip +-5.0 rad: the robot simulator's soft stops (robots.md);
    knee [-0.5, 2.8] rad: not published - chosen: the folded (lying down) pose of the robot
      software has the knee near 2.7; the knee does not need to hyperextend, -0.5 leaves room
      to pass through straight.
    effort = gear * 3 N m max motor torque: 18 / 18 / 28 N m (spine clamps at 17 / 17 / 26);
    velocity = no-load speed of a DC motor model, 24 V / KT (0.05 N m/A) = 480 rad/s at the
      motor, over the gear: 80 / 80 / 51.4 rad/s.
  Joint damping 0.01 N m s/rad and dry friction 0.2 N m (robots.md) in <dynamics>.
  Visuals are plain boxes and cylinders; collision geometry only for the trunk box
  (0.38 x 0.098 x 0.10) and the foot spheres.
-->
<robot name="mini_cheetah">

  <material name="body"><color rgba="0.25 0.25 0.28 1"/></material>
  <material name="leg"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="foot"><color rgba="0.1 0.1 0.1 1"/></material>

  <link name="trunk">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3.3"/>
      <inertia ixx="0.011253" ixy="0" ixz="0" iyy="0.036203" iyz="0" izz="0.042673"/>
    </inertial>
    <visual><geometry><box size="0.38 0.098 0.10"/></geometry><material name="body"/></visual>
    <collision><geometry><box size="0.38 0.098 0.10"/></geometry></collision>
  </link>

  <!-- ================= FR leg ================= -->
  <joint name="FR_abad_rotor_mount" type="fixed">
    <parent link="trunk"/>
    <child link="FR_abad_rotor"/>
    <origin xyz="0.125 -0.049 0" rpy="0 0 0"/>
  </joint>
  <link name="FR_abad_rotor">  <!-- spin axis x -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="6.3e-05" ixy="0" ixz="0" iyy="3.3e-05" iyz="0" izz="3.3e-05"/>
    </inertial>
  </link>
  <joint name="FR_abad" type="revolute">
    <parent link="trunk"/>
    <child link="FR_abad"/>
    <origin xyz="0.19 -0.049 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.5" effort="18" velocity="80"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="FR_abad">
    <inertial>
      <origin xyz="0 -0.036 0" rpy="0 0 0"/>
      <mass value="0.54"/>
      <inertia ixx="0.000381" ixy="-5.8e-05" ixz="4.5e-07" iyy="0.00056" iyz="-9.5e-07" izz="0.000444"/>
    </inertial>
    <visual><origin xyz="0 -0.031 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.045" length="0.062"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="FR_hip_rotor_mount" type="fixed">
    <parent link="FR_abad"/>
    <child link="FR_hip_rotor"/>
    <origin xyz="0 -0.04 0" rpy="0 0 0"/>
  </joint>
  <link name="FR_hip_rotor">  <!-- spin axis y -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="3.3e-05" ixy="0" ixz="0" iyy="6.3e-05" iyz="0" izz="3.3e-05"/>
    </inertial>
  </link>
  <joint name="FR_hip" type="revolute">
    <parent link="FR_abad"/>
    <child link="FR_thigh"/>
    <origin xyz="0 -0.062 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-5.0" upper="5.0" effort="18" velocity="80"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="FR_thigh">  <!-- inertia repaired, see header -->
    <inertial>
      <origin xyz="0 0.016 -0.02" rpy="0 0 0"/>
      <mass value="0.634"/>
      <inertia ixx="0.0019830096" ixy="-0.0002449996" ixz="-1.18474e-05" iyy="0.002103" iyz="1.5437e-06" izz="0.0005468268"/>
    </inertial>
    <visual><origin xyz="0 0 -0.1045" rpy="0 0 0"/><geometry><box size="0.03 0.03 0.209"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="FR_knee_rotor_mount" type="fixed">
    <parent link="FR_thigh"/>
    <child link="FR_knee_rotor"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="FR_knee_rotor">  <!-- spin axis y; location chosen, see header -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="3.3e-05" ixy="0" ixz="0" iyy="6.3e-05" iyz="0" izz="3.3e-05"/>
    </inertial>
  </link>
  <joint name="FR_knee" type="revolute">
    <parent link="FR_thigh"/>
    <child link="FR_shank"/>
    <origin xyz="0 0 -0.209" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.5" upper="2.8" effort="28" velocity="51.4"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="FR_shank">
    <inertial>
      <origin xyz="0 0 -0.061" rpy="0 0 0"/>
      <mass value="0.064"/>
      <inertia ixx="0.000245" ixy="0" ixz="0" iyy="0.000248" iyz="0" izz="6e-06"/>
    </inertial>
    <visual><origin xyz="0 -0.004 -0.0975" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.195"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="FR_foot_fixed" type="fixed">
    <parent link="FR_shank"/>
    <child link="FR_foot"/>
    <origin xyz="0 -0.004 -0.195" rpy="0 0 0"/>
  </joint>
  <link name="FR_foot">  <!-- contact sphere centre -->
    <visual><geometry><sphere radius="0.0195"/></geometry><material name="foot"/></visual>
    <collision><geometry><sphere radius="0.0195"/></geometry></collision>
  </link>

  <!-- ================= FL leg ================= -->
  <joint name="FL_abad_rotor_mount" type="fixed">
    <parent link="trunk"/>
    <child link="FL_abad_rotor"/>
    <origin xyz="0.125 0.049 0" rpy="0 0 0"/>
  </joint>
  <link name="FL_abad_rotor">  <!-- spin axis x -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="6.3e-05" ixy="0" ixz="0" iyy="3.3e-05" iyz="0" izz="3.3e-05"/>
    </inertial>
  </link>
  <joint name="FL_abad" type="revolute">
    <parent link="trunk"/>
    <child link="FL_abad"/>
    <origin xyz="0.19 0.049 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.5" effort="18" velocity="80"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="FL_abad">
    <inertial>
      <origin xyz="0 0.036 0" rpy="0 0 0"/>
      <mass value="0.54"/>
      <inertia ixx="0.000381" ixy="5.8e-05" ixz="4.5e-07" iyy="0.00056" iyz="9.5e-07" izz="0.000444"/>
    </inertial>
    <visual><origin xyz="0 0.031 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.045" length="0.062"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="FL_hip_rotor_mount" type="fixed">
    <parent link="FL_abad"/>
    <child link="FL_hip_rotor"/>
    <origin xyz="0 0.04 0" rpy="0 0 0"/>
  </joint>
  <link name="FL_hip_rotor">  <!-- spin axis y -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="3.3e-05" ixy="0" ixz="0" iyy="6.3e-05" iyz="0" izz="3.3e-05"/>
    </inertial>
  </link>
  <joint name="FL_hip" type="revolute">
    <parent link="FL_abad"/>
    <child link="FL_thigh"/>
    <origin xyz="0 0.062 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-5.0" upper="5.0" effort="18" velocity="80"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="FL_thigh">  <!-- inertia repaired, see header -->
    <inertial>
      <origin xyz="0 -0.016 -0.02" rpy="0 0 0"/>
      <mass value="0.634"/>
      <inertia ixx="0.0019830096" ixy="0.0002449996" ixz="-1.18474e-05" iyy="0.002103" iyz="-1.5437e-06" izz="0.0005468268"/>
    </inertial>
    <visual><origin xyz="0 0 -0.1045" rpy="0 0 0"/><geometry><box size="0.03 0.03 0.209"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="FL_knee_rotor_mount" type="fixed">
    <parent link="FL_thigh"/>
    <child link="FL_knee_rotor"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="FL_knee_rotor">  <!-- spin axis y; location chosen, see header -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="3.3e-05" ixy="0" ixz="0" iyy="6.3e-05" iyz="0" izz="3.3e-05"/>
    </inertial>
  </link>
  <joint name="FL_knee" type="revolute">
    <parent link="FL_thigh"/>
    <child link="FL_shank"/>
    <origin xyz="0 0 -0.209" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.5" upper="2.8" effort="28" velocity="51.4"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="FL_shank">
    <inertial>
      <origin xyz="0 0 -0.061" rpy="0 0 0"/>
      <mass value="0.064"/>
      <inertia ixx="0.000245" ixy="0" ixz="0" iyy="0.000248" iyz="0" izz="6e-06"/>
    </inertial>
    <visual><origin xyz="0 0.004 -0.0975" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.195"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="FL_foot_fixed" type="fixed">
    <parent link="FL_shank"/>
    <child link="FL_foot"/>
    <origin xyz="0 0.004 -0.195" rpy="0 0 0"/>
  </joint>
  <link name="FL_foot">  <!-- contact sphere centre -->
    <visual><geometry><sphere radius="0.0195"/></geometry><material name="foot"/></visual>
    <collision><geometry><sphere radius="0.0195"/></geometry></collision>
  </link>

  <!-- ================= HR leg ================= -->
  <joint name="HR_abad_rotor_mount" type="fixed">
    <parent link="trunk"/>
    <child link="HR_abad_rotor"/>
    <origin xyz="-0.125 -0.049 0" rpy="0 0 0"/>
  </joint>
  <link name="HR_abad_rotor">  <!-- spin axis x -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="6.3e-05" ixy="0" ixz="0" iyy="3.3e-05" iyz="0" izz="3.3e-05"/>
    </inertial>
  </link>
  <joint name="HR_abad" type="revolute">
    <parent link="trunk"/>
    <child link="HR_abad"/>
    <origin xyz="-0.19 -0.049 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.5" effort="18" velocity="80"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="HR_abad">
    <inertial>
      <origin xyz="0 -0.036 0" rpy="0 0 0"/>
      <mass value="0.54"/>
      <inertia ixx="0.000381" ixy="-5.8e-05" ixz="4.5e-07" iyy="0.00056" iyz="-9.5e-07" izz="0.000444"/>
    </inertial>
    <visual><origin xyz="0 -0.031 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.045" length="0.062"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="HR_hip_rotor_mount" type="fixed">
    <parent link="HR_abad"/>
    <child link="HR_hip_rotor"/>
    <origin xyz="0 -0.04 0" rpy="0 0 0"/>
  </joint>
  <link name="HR_hip_rotor">  <!-- spin axis y -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="3.3e-05" ixy="0" ixz="0" iyy="6.3e-05" iyz="0" izz="3.3e-05"/>
    </inertial>
  </link>
  <joint name="HR_hip" type="revolute">
    <parent link="HR_abad"/>
    <child link="HR_thigh"/>
    <origin xyz="0 -0.062 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-5.0" upper="5.0" effort="18" velocity="80"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="HR_thigh">  <!-- inertia repaired, see header -->
    <inertial>
      <origin xyz="0 0.016 -0.02" rpy="0 0 0"/>
      <mass value="0.634"/>
      <inertia ixx="0.0019830096" ixy="-0.0002449996" ixz="-1.18474e-05" iyy="0.002103" iyz="1.5437e-06" izz="0.0005468268"/>
    </inertial>
    <visual><origin xyz="0 0 -0.1045" rpy="0 0 0"/><geometry><box size="0.03 0.03 0.209"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="HR_knee_rotor_mount" type="fixed">
    <parent link="HR_thigh"/>
    <child link="HR_knee_rotor"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="HR_knee_rotor">  <!-- spin axis y; location chosen, see header -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="3.3e-05" ixy="0" ixz="0" iyy="6.3e-05" iyz="0" izz="3.3e-05"/>
    </inertial>
  </link>
  <joint name="HR_knee" type="revolute">
    <parent link="HR_thigh"/>
    <child link="HR_shank"/>
    <origin xyz="0 0 -0.209" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.5" upper="2.8" effort="28" velocity="51.4"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="HR_shank">
    <inertial>
      <origin xyz="0 0 -0.061" rpy="0 0 0"/>
      <mass value="0.064"/>
      <inertia ixx="0.000245" ixy="0" ixz="0" iyy="0.000248" iyz="0" izz="6e-06"/>
    </inertial>
    <visual><origin xyz="0 -0.004 -0.0975" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.195"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="HR_foot_fixed" type="fixed">
    <parent link="HR_shank"/>
    <child link="HR_foot"/>
    <origin xyz="0 -0.004 -0.195" rpy="0 0 0"/>
  </joint>
  <link name="HR_foot">  <!-- contact sphere centre -->
    <visual><geometry><sphere radius="0.0195"/></geometry><material name="foot"/></visual>
    <collision><geometry><sphere radius="0.0195"/></geometry></collision>
  </link>

  <!-- ================= HL leg ================= -->
  <joint name="HL_abad_rotor_mount" type="fixed">
    <parent link="trunk"/>
    <child link="HL_abad_rotor"/>
    <origin xyz="-0.125 0.049 0" rpy="0 0 0"/>
  </joint>
  <link name="HL_abad_rotor">  <!-- spin axis x -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="6.3e-05" ixy="0" ixz="0" iyy="3.3e-05" iyz="0" izz="3.3e-05"/>
    </inertial>
  </link>
  <joint name="HL_abad" type="revolute">
    <parent link="trunk"/>
    <child link="HL_abad"/>
    <origin xyz="-0.19 0.049 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.5" effort="18" velocity="80"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="HL_abad">
    <inertial>
      <origin xyz="0 0.036 0" rpy="0 0 0"/>
      <mass value="0.54"/>
      <inertia ixx="0.000381" ixy="5.8e-05" ixz="4.5e-07" iyy="0.00056" iyz="9.5e-07" izz="0.000444"/>
    </inertial>
    <visual><origin xyz="0 0.031 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.045" length="0.062"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="HL_hip_rotor_mount" type="fixed">
    <parent link="HL_abad"/>
    <child link="HL_hip_rotor"/>
    <origin xyz="0 0.04 0" rpy="0 0 0"/>
  </joint>
  <link name="HL_hip_rotor">  <!-- spin axis y -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="3.3e-05" ixy="0" ixz="0" iyy="6.3e-05" iyz="0" izz="3.3e-05"/>
    </inertial>
  </link>
  <joint name="HL_hip" type="revolute">
    <parent link="HL_abad"/>
    <child link="HL_thigh"/>
    <origin xyz="0 0.062 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-5.0" upper="5.0" effort="18" velocity="80"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="HL_thigh">  <!-- inertia repaired, see header -->
    <inertial>
      <origin xyz="0 -0.016 -0.02" rpy="0 0 0"/>
      <mass value="0.634"/>
      <inertia ixx="0.0019830096" ixy="0.0002449996" ixz="-1.18474e-05" iyy="0.002103" iyz="-1.5437e-06" izz="0.0005468268"/>
    </inertial>
    <visual><origin xyz="0 0 -0.1045" rpy="0 0 0"/><geometry><box size="0.03 0.03 0.209"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="HL_knee_rotor_mount" type="fixed">
    <parent link="HL_thigh"/>
    <child link="HL_knee_rotor"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="HL_knee_rotor">  <!-- spin axis y; location chosen, see header -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.055"/>
      <inertia ixx="3.3e-05" ixy="0" ixz="0" iyy="6.3e-05" iyz="0" izz="3.3e-05"/>
    </inertial>
  </link>
  <joint name="HL_knee" type="revolute">
    <parent link="HL_thigh"/>
    <child link="HL_shank"/>
    <origin xyz="0 0 -0.209" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.5" upper="2.8" effort="28" velocity="51.4"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="HL_shank">
    <inertial>
      <origin xyz="0 0 -0.061" rpy="0 0 0"/>
      <mass value="0.064"/>
      <inertia ixx="0.000245" ixy="0" ixz="0" iyy="0.000248" iyz="0" izz="6e-06"/>
    </inertial>
    <visual><origin xyz="0 0.004 -0.0975" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.195"/></geometry><material name="leg"/></visual>
  </link>
  <joint name="HL_foot_fixed" type="fixed">
    <parent link="HL_shank"/>
    <child link="HL_foot"/>
    <origin xyz="0 0.004 -0.195" rpy="0 0 0"/>
  </joint>
  <link name="HL_foot">  <!-- contact sphere centre -->
    <visual><geometry><sphere radius="0.0195"/></geometry><material name="foot"/></visual>
    <collision><geometry><sphere radius="0.0195"/></geometry></collision>
  </link>

</robot>
