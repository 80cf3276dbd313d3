# Unitree A1: everything about the robot that the URDF cannot say (schema agreed with the
# RobotConfig loader). Sources: robots.md (the project's collection of the robots' published
# parameters, kept beside the repository in ../shared/, not in it); choices are marked "chosen"
# with the reason.
robot: a1
urdf: a1.urdf
base_link: trunk
legs:                                   # order of q and v: mato's FR, FL, HR, HL = Unitree's FR, FL, RR, RL
  - name: FR
    joints: [FR_hip_joint, FR_thigh_joint, FR_calf_joint]
    foot_frame: FR_foot
  - name: FL
    joints: [FL_hip_joint, FL_thigh_joint, FL_calf_joint]
    foot_frame: FL_foot
  - name: HR
    joints: [RR_hip_joint, RR_thigh_joint, RR_calf_joint]
    foot_frame: RR_foot
  - name: HL
    joints: [RL_hip_joint, RL_thigh_joint, RL_calf_joint]
    foot_frame: RL_foot
foot_radius: 0.02                       # robots.md: foot sphere radius about 0.02, centred at the foot frame
# Operating limits. Positions and velocities: the published limits (= the URDF's).
# Effort: hip 20 N m (published); thigh and calf 33.5 N m, the value controllers commonly use
# (robots.md), inside the published 55 N m peak.
# No torque-speed line (stall_torque / no_load_speed): the A1's motor constants are not
# published (robots.md lists only the limits above), so only `effort` bounds the torque.
joint_limits:
  abad: {lower: -0.803, upper: 0.803, velocity: 52.4, effort: 20.0}
  hip:  {lower: -1.047, upper: 4.189, velocity: 28.6, effort: 33.5}
  knee: {lower: -2.697, upper: -0.916, velocity: 28.6, effort: 33.5}
# Chosen: rotor inertia is not published, the rotors are not modelled separately.
armature: [0.0, 0.0, 0.0]
# Chosen standing gains (N m/rad, N m s/rad). kp 100: stance loads are about 30 N per foot,
# i.e. about 4.4 N m at the calf and 2.6 N m at the hip (foot 0.085 m outboard of the hip axis),
# so a pure PD stand sags by at most 0.044 rad. kd 2: a swinging calf (about 0.006 kg m^2, no
# armature) is damped at ratio about 1.3, and kd / I * 0.002 s = 0.7 < 2 keeps a 500 Hz
# explicit loop stable.
pd_gains:
  kp: [100.0, 100.0, 100.0]
  kd: [2.0, 2.0, 2.0]
# Feet (foot frames = sphere centres) straight under the thigh joints at z = foot_radius, trunk
# at base_height: span 0.30 - 0.02 = 0.28 m, legs 0.2 / 0.2 m -> thigh = acos(0.28 / 0.4) =
# 0.795399, calf = -2 * thigh = -1.590798. Checked by forward kinematics of the URDF: feet at
# (+-0.183, +-0.13205, 0.02).
standing_pose:
  base_height: 0.30
  joints: [0.0, 0.795399, -1.590798,
           0.0, 0.795399, -1.590798,
           0.0, 0.795399, -1.590798,
           0.0, 0.795399, -1.590798]
