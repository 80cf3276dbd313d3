# Trot, Mini Cheetah: trot.yaml's contact schedule, with the body and feet pinned so that it can
# be flown (trot.yaml itself is kept as it was: tests of the planners build on its free
# footholds). The paper names the trot as an input motion (Sec. II) but gives no timings;
# everything here is chosen. Gait: 0.1 s four-leg stance to start, then the diagonal pairs
# FR+HL and FL+HR alternate with 0.2 s swings (no flight phase, duty factor 0.5), then a 0.1 s
# four-leg stance at rest to end (trot_5s.yaml: 0.3 s). Nominal stand: base 0.29 m, feet under
# the hips at x = +-0.19, y = +-0.115.
# Body: speed profile from rest to v = 0.4 / 0.7 m/s (0.4 m in all) over T_r = 0.4 s
# (smoothstep velocity: x = v T_r (u^3 - u^4/2), u = t / T_r; then x = v (T_r/2 + t - T_r)),
# and its mirror image over the 0.4 s before the final stance, so the body is at rest from
# T_e = T - 0.1 s on, v (T_e - T_r) forward. Waypoints every 0.2 s (the middle of every swing)
# hold the base on that profile at the standing height, level, facing +x,
# and place the feet: each stance foothold under its hip at the middle of its stance
# (x_base(mid) +- 0.19), each swing foot at the midpoint of its footholds, 0.05 m up. The feet
# are left to the planner from 1.0 s on (the last footholds; the last swing of FL and HR).
# Why all this (docs/control.md, "Trot"): with only the initial and final poses nothing in the
# planners' costs fixes a walking gait's height, heading, footholds or swing height. The
# centroidal plan then rose to the top of its kinematic box (base 0.395 m, legs near straight),
# minimised foot travel by stepping short (the feet ended 0.15 m behind the hips, the box
# edge), slid its swing feet along the ground (the whole body's dipped 6 cm into it), and ended
# 2.9 deg off in yaw; every controller fell on that plan within 1.5 s. A 0.1 s final stance
# (the body still braking) made the 5 s trot roll 24 deg in its last steps; 0.3 s does not.
# The final pose also asks for zero angular velocity: without it the whole-body plan ended
# with L_z = 0.29 kg m^2/s on a standing robot and its last stance's forces jumped between legs.
name: trot_walk
description: walking trot at standing height, 0.4 m forward in 1.2 s, from rest to rest (trot.yaml pinned)
robot: mini_cheetah
duration: 1.2
contacts:            # stance intervals [start, end] in s, per leg
  FR: [[0.0, 0.3], [0.5, 0.7], [0.9, 1.2]]
  FL: [[0.0, 0.1], [0.3, 0.5], [0.7, 0.9], [1.1, 1.2]]
  HR: [[0.0, 0.1], [0.3, 0.5], [0.7, 0.9], [1.1, 1.2]]
  HL: [[0.0, 0.3], [0.5, 0.7], [0.9, 1.2]]
initial:
  position: [0.0, 0.0, 0.29]
  rpy: [0.0, 0.0, 0.0]
  feet:
    FR: [0.19, -0.115, 0.0]
    FL: [0.19, 0.115, 0.0]
    HR: [-0.19, -0.115, 0.0]
    HL: [-0.19, 0.115, 0.0]
waypoints:
  - time: 0.2
    position: [0.0214, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [0.19, -0.115, 0.0], FL: [0.2471, 0.115, 0.05], HR: [-0.1329, -0.115, 0.05], HL: [-0.19, 0.115, 0.0]}
  - time: 0.4
    position: [0.1143, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [0.3043, -0.115, 0.05], FL: [0.3043, 0.115, 0.0], HR: [-0.0757, -0.115, 0.0], HL: [-0.0757, 0.115, 0.05]}
  - time: 0.6
    position: [0.2286, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [0.4186, -0.115, 0.0], FL: [0.417, 0.115, 0.05], HR: [0.037, -0.115, 0.05], HL: [0.0386, 0.115, 0.0]}
  - time: 0.8
    position: [0.3397, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [0.5043, -0.115, 0.05], FL: [0.5297, 0.115, 0.0], HR: [0.1497, -0.115, 0.0], HL: [0.1243, 0.115, 0.05]}
  - time: 1
    position: [0.3969, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
final:
  position: [0.4, 0.0, 0.29]
  rpy: [0.0, 0.0, 0.0]
  linear_velocity: [0.0, 0.0, 0.0]
  angular_velocity: [0.0, 0.0, 0.0]
terrain:
  ground_height: 0.0
gravity: [0.0, 0.0, -9.81]
options:
  ellipsoid: false
  time_step: 0.01
  friction: 0.6
  consensus_iterations: 3
  # The MPC flies this trot tilted up to 23 deg (min up 0.92) when the WBD tracks CEN's angular
  # momentum with the planner's 1e3; with 1e2 it stays within 16 deg (flight_trot).
  wholebody_tracking:
    angular_momentum: 100
