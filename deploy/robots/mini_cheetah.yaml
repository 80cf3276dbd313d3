# MIT Mini Cheetah: everything about the robot that the URDF cannot say (schema agreed with the
# RobotConfig loader). Sources: robots.md (the project's collection of the robots' published
# parameters, kept beside the repository in ../shared/, not in it); choices are marked "chosen"
# with the reason.
robot: mini_cheetah
urdf: mini_cheetah.urdf
base_link: trunk
legs:                                   # order of q and v: FR, FL, HR, HL (= spine leg index 0..3)
  - name: FR
    joints: [FR_abad, FR_hip, FR_knee]
    foot_frame: FR_foot
  - name: FL
    joints: [FL_abad, FL_hip, FL_knee]
    foot_frame: FL_foot
  - name: HR
    joints: [HR_abad, HR_hip, HR_knee]
    foot_frame: HR_foot
  - name: HL
    joints: [HL_abad, HL_hip, HL_knee]
    foot_frame: HL_foot
# Chosen: the foot frame is the centre of the rubber foot sphere; about 0.02 m radius.
foot_radius: 0.0195
# Operating limits, inside the URDF's hard limits (abad +-1.5, hip +-5.0, knee [-0.5, 2.8]).
# Positions: chosen 0.1-0.2 rad inside the simulator soft stops so plans never lean on them.
# Effort: the spine's torque clamps 17 / 17 / 26 N m (robots.md).
# Velocity: speed at which the full 3 N m motor torque is still available, DC model
#   w = (V - tau R / KT) / KT = (24 - 3 * 0.173 / 0.05) / 0.05 = 272 rad/s at the motor,
#   over the gear 6 / 6 / 9.33 -> 45.4 / 45.4 / 29.2 rad/s, rounded down.
# Torque-speed line (optional fields, joint side): tau_max(w) = min(effort, stall_torque
#   (1 - |w| / no_load_speed)), the DC motor at the full battery voltage (robots.md: KT 0.05
#   N m/A, R 0.173 ohm, 24 V, gears G = 6 / 6 / 9.33):
#   no_load_speed = V / (KT G) = 24 / (0.05 G) = 80.0 / 80.0 / 51.4 rad/s,
#   stall_torque = G KT V / R = G * 0.05 * 24 / 0.173 = 41.6 / 41.6 / 64.7 N m.
#   The effort clamp binds up to |w| = 47.3 / 47.3 / 30.7 rad/s, the line above that.
joint_limits:
  abad: {lower: -1.4, upper: 1.4, velocity: 45.0, effort: 17.0, stall_torque: 41.6, no_load_speed: 80.0}
  hip:  {lower: -4.8, upper: 4.8, velocity: 45.0, effort: 17.0, stall_torque: 41.6, no_load_speed: 80.0}
  knee: {lower: -0.2, upper: 2.7, velocity: 29.0, effort: 26.0, stall_torque: 64.7, no_load_speed: 51.4}
# Rotor spin inertia reflected through the gear: gear^2 * 63e-6 kg m^2 (the rotor masses and
# their non-spinning inertia are links in the URDF).
armature: [0.002268, 0.002268, 0.005484]
# Chosen standing gains (joint side, N m/rad and N m s/rad). kp 80: the stance knee carries
# about 22 N * 0.15 m = 3.3 N m, so a pure PD stand sags only 0.04 rad; the hip torque is near
# zero with the feet under the hips. kd 2: damping ratio about 0.9 (hip) to 1.3 (knee) for a
# swinging leg (joint inertia incl. armature 0.014 / 0.0075 kg m^2) and about 0.4 with the body
# weight on the leg; kd / I * 0.002 s stays far below 2, so the 500 Hz loop is stable.
pd_gains:
  kp: [80.0, 80.0, 80.0]
  kd: [2.0, 2.0, 2.0]
# Feet (foot frames) straight under the hip joints, at z = foot_radius, trunk level at
# base_height: hip-to-foot span 0.29 - 0.0195 = 0.2705 m, legs 0.209 / 0.195 m ->
# knee = acos((0.2705^2 - 0.209^2 - 0.195^2) / (2 * 0.209 * 0.195)) = 1.675709,
# hip = -atan2(0.195 sin(knee), 0.209 + 0.195 cos(knee)) = -0.799379. Checked by forward
# kinematics of the URDF: feet at (+-0.19, +-0.115, 0.0195).
standing_pose:
  base_height: 0.29
  joints: [0.0, -0.799379, 1.675709,
           0.0, -0.799379, 1.675709,
           0.0, -0.799379, 1.675709,
           0.0, -0.799379, 1.675709]
# Spine-board joint conversion (robots.md), per leg index 0..3 = FR, FL, HR, HL:
#   spine_q = q * sign + offset (knee: q / sign + offset), spine_qd = qd * sign (knee: / sign),
#   spine_tau = tau * sign; reply q = (spine_q - offset) * sign, qd = spine_qd * sign.
spine:
  abad_sign: [-1, -1, 1, 1]
  abad_offset: [0, 0, 0, 0]
  hip_sign: [-1, 1, -1, 1]
  hip_offset: [1.5707963267948966, -1.5707963267948966, -1.5707963267948966, 1.5707963267948966]
  knee_sign: [-0.6429, 0.6429, -0.6429, 0.6429]
  knee_offset: [4.35, -4.35, -4.35, 4.35]
# Sensor error levels for simulated flights (mato::sim::SensorNoise; SI units). Sources:
#   IMU: VectorNav VN-100 (robots.md: the Mini Cheetah's IMU), VN-100 datasheet (VectorNav
#     Technologies, "VN-100 IMU/AHRS" product datasheet, specifications table): gyro noise
#     density 0.0035 deg/s/sqrt(Hz) -> 6.11e-5 rad/s/sqrt(Hz); gyro in-run bias stability
#     < 10 deg/h -> 4.85e-5 rad/s; accelerometer noise density 0.14 mg/sqrt(Hz) -> 1.37e-3
#     m/s^2/sqrt(Hz); accelerometer in-run bias stability < 0.04 mg -> 3.9e-4 m/s^2; attitude
#     accuracy pitch/roll 0.5 deg (static) -> 8.7e-3 rad, heading 2.0 deg (magnetic) -> 0.035 rad.
#   Encoders: the actuator's rotor encoder (the Mini Cheetah actuator thesis, B. Katz, MIT 2018:
#     an AS5047P magnetic encoder on the motor), ams AS5047P datasheet: 14-bit resolution ->
#     2 pi / 16384 = 3.83e-4 rad at the rotor, / gear 6 / 6 / 9.33 (robots.md) = 6.39e-5 /
#     6.39e-5 / 4.11e-5 rad at the joint; integral non-linearity about 0.34 deg at the rotor ->
#     9.9e-4 / 9.9e-4 / 6.4e-4 rad at the joint, used as a per-flight offset (1 sigma).
#     velocity_noise: chosen (no datasheet figure): the rate from two readings one 500 Hz period
#     apart, sqrt(2) x (resolution / sqrt(12)) / 0.002 s = 0.013 / 0.013 / 0.0084 rad/s.
#   These figures were transcribed from the published datasheets without a copy at hand here:
#   check them against the current datasheet revisions before quoting them.
sensors:
  imu:
    gyro_noise_density: 6.11e-5
    gyro_bias: 4.85e-5
    accel_noise_density: 1.37e-3
    accel_bias: 3.9e-4
    attitude_error: 8.7e-3
    heading_error: 0.035
  encoders:
    resolution: [6.39e-5, 6.39e-5, 4.11e-5]
    bias: [9.9e-4, 9.9e-4, 6.4e-4]
    velocity_noise: [0.013, 0.013, 0.0084]
