# Trot, Mini Cheetah, 5 s: trot_walk.yaml's gait and rules, repeated. The paper names the trot as
# an input motion (Sec. II) but gives no timings; everything here is chosen. Gait: 0.1 s four-leg
# stance to start, then the diagonal pairs
# FR+HL and FL+HR alternate with 0.2 s swings (no flight phase, duty factor 0.5), then a 0.3 s
# four-leg stance at rest to end. Nominal stand: base 0.29 m, feet under the hips at
# x = +-0.19, y = +-0.115.
# Body: speed profile from rest to v = 0.4 m/s over T_r = 0.4 s (smoothstep velocity:
# x = v T_r (u^3 - u^4/2), u = t / T_r; then x = v (T_r/2 + t - T_r)), and its mirror image over
# the 0.4 s before the final stance, so the body is at rest from T_e = T - 0.3 s on,
# v (T_e - T_r) forward. Waypoints every 0.2 s (the
# middle of every swing) hold the base on that profile at the standing height, level, facing +x,
# and place the feet: each stance foothold under its hip at the middle of its stance
# (x_base(mid) +- 0.19), each swing foot at the midpoint of its footholds, 0.05 m up.
# Why all this (docs/control.md, "Trot"): with only the initial and final poses nothing in the
# planners' costs fixes a walking gait's height, heading, footholds or swing height. The
# centroidal plan then rose to the top of its kinematic box (base 0.395 m, legs near straight),
# minimised foot travel by stepping short (the feet ended 0.15 m behind the hips, the box
# edge), slid its swing feet along the ground (the whole body's dipped 6 cm into it), and ended
# 2.9 deg off in yaw; every controller fell on that plan within 1.5 s. A 0.1 s final stance
# (the body still braking) made the 5 s trot roll 24 deg in its last steps; 0.3 s does not.
# The final pose also asks for zero angular velocity: without it the whole-body plan ended
# with L_z = 0.29 kg m^2/s on a standing robot and its last stance's forces jumped between legs.
name: trot_5s
description: walking trot at standing height, 1.72 m forward in 5 s, from rest to rest
robot: mini_cheetah
duration: 5
contacts:            # stance intervals [start, end] in s, per leg
  FR: [[0.0, 0.3], [0.5, 0.7], [0.9, 1.1], [1.3, 1.5], [1.7, 1.9], [2.1, 2.3], [2.5, 2.7], [2.9, 3.1], [3.3, 3.5], [3.7, 3.9], [4.1, 4.3], [4.5, 5.0]]
  FL: [[0.0, 0.1], [0.3, 0.5], [0.7, 0.9], [1.1, 1.3], [1.5, 1.7], [1.9, 2.1], [2.3, 2.5], [2.7, 2.9], [3.1, 3.3], [3.5, 3.7], [3.9, 4.1], [4.3, 4.5], [4.7, 5.0]]
  HR: [[0.0, 0.1], [0.3, 0.5], [0.7, 0.9], [1.1, 1.3], [1.5, 1.7], [1.9, 2.1], [2.3, 2.5], [2.7, 2.9], [3.1, 3.3], [3.5, 3.7], [3.9, 4.1], [4.3, 4.5], [4.7, 5.0]]
  HL: [[0.0, 0.3], [0.5, 0.7], [0.9, 1.1], [1.3, 1.5], [1.7, 1.9], [2.1, 2.3], [2.5, 2.7], [2.9, 3.1], [3.3, 3.5], [3.7, 3.9], [4.1, 4.3], [4.5, 5.0]]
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
    position: [0.015, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [0.19, -0.115, 0.0], FL: [0.23, 0.115, 0.05], HR: [-0.15, -0.115, 0.05], HL: [-0.19, 0.115, 0.0]}
  - time: 0.4
    position: [0.08, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [0.27, -0.115, 0.05], FL: [0.27, 0.115, 0.0], HR: [-0.11, -0.115, 0.0], HL: [-0.11, 0.115, 0.05]}
  - time: 0.6
    position: [0.16, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [0.35, -0.115, 0.0], FL: [0.35, 0.115, 0.05], HR: [-0.03, -0.115, 0.05], HL: [-0.03, 0.115, 0.0]}
  - time: 0.8
    position: [0.24, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [0.43, -0.115, 0.05], FL: [0.43, 0.115, 0.0], HR: [0.05, -0.115, 0.0], HL: [0.05, 0.115, 0.05]}
  - time: 1
    position: [0.32, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [0.51, -0.115, 0.0], FL: [0.51, 0.115, 0.05], HR: [0.13, -0.115, 0.05], HL: [0.13, 0.115, 0.0]}
  - time: 1.2
    position: [0.4, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [0.59, -0.115, 0.05], FL: [0.59, 0.115, 0.0], HR: [0.21, -0.115, 0.0], HL: [0.21, 0.115, 0.05]}
  - time: 1.4
    position: [0.48, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [0.67, -0.115, 0.0], FL: [0.67, 0.115, 0.05], HR: [0.29, -0.115, 0.05], HL: [0.29, 0.115, 0.0]}
  - time: 1.6
    position: [0.56, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [0.75, -0.115, 0.05], FL: [0.75, 0.115, 0.0], HR: [0.37, -0.115, 0.0], HL: [0.37, 0.115, 0.05]}
  - time: 1.8
    position: [0.64, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [0.83, -0.115, 0.0], FL: [0.83, 0.115, 0.05], HR: [0.45, -0.115, 0.05], HL: [0.45, 0.115, 0.0]}
  - time: 2
    position: [0.72, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [0.91, -0.115, 0.05], FL: [0.91, 0.115, 0.0], HR: [0.53, -0.115, 0.0], HL: [0.53, 0.115, 0.05]}
  - time: 2.2
    position: [0.8, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [0.99, -0.115, 0.0], FL: [0.99, 0.115, 0.05], HR: [0.61, -0.115, 0.05], HL: [0.61, 0.115, 0.0]}
  - time: 2.4
    position: [0.88, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [1.07, -0.115, 0.05], FL: [1.07, 0.115, 0.0], HR: [0.69, -0.115, 0.0], HL: [0.69, 0.115, 0.05]}
  - time: 2.6
    position: [0.96, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [1.15, -0.115, 0.0], FL: [1.15, 0.115, 0.05], HR: [0.77, -0.115, 0.05], HL: [0.77, 0.115, 0.0]}
  - time: 2.8
    position: [1.04, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [1.23, -0.115, 0.05], FL: [1.23, 0.115, 0.0], HR: [0.85, -0.115, 0.0], HL: [0.85, 0.115, 0.05]}
  - time: 3
    position: [1.12, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [1.31, -0.115, 0.0], FL: [1.31, 0.115, 0.05], HR: [0.93, -0.115, 0.05], HL: [0.93, 0.115, 0.0]}
  - time: 3.2
    position: [1.2, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [1.39, -0.115, 0.05], FL: [1.39, 0.115, 0.0], HR: [1.01, -0.115, 0.0], HL: [1.01, 0.115, 0.05]}
  - time: 3.4
    position: [1.28, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [1.47, -0.115, 0.0], FL: [1.47, 0.115, 0.05], HR: [1.09, -0.115, 0.05], HL: [1.09, 0.115, 0.0]}
  - time: 3.6
    position: [1.36, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [1.55, -0.115, 0.05], FL: [1.55, 0.115, 0.0], HR: [1.17, -0.115, 0.0], HL: [1.17, 0.115, 0.05]}
  - time: 3.8
    position: [1.44, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [1.63, -0.115, 0.0], FL: [1.63, 0.115, 0.05], HR: [1.25, -0.115, 0.05], HL: [1.25, 0.115, 0.0]}
  - time: 4
    position: [1.52, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [1.71, -0.115, 0.05], FL: [1.71, 0.115, 0.0], HR: [1.33, -0.115, 0.0], HL: [1.33, 0.115, 0.05]}
  - time: 4.2
    position: [1.6, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [1.79, -0.115, 0.0], FL: [1.7889, 0.115, 0.05], HR: [1.4089, -0.115, 0.05], HL: [1.41, 0.115, 0.0]}
  - time: 4.4
    position: [1.6778, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [1.85, -0.115, 0.05], FL: [1.8678, 0.115, 0.0], HR: [1.4878, -0.115, 0.0], HL: [1.47, 0.115, 0.05]}
  - time: 4.6
    position: [1.7178, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [1.91, -0.115, 0.0], FL: [1.8889, 0.115, 0.05], HR: [1.5089, -0.115, 0.05], HL: [1.53, 0.115, 0.0]}
  - time: 4.8
    position: [1.72, 0.0, 0.29]
    rpy: [0.0, 0.0, 0.0]
    feet: {FR: [1.91, -0.115, 0.0], FL: [1.91, 0.115, 0.0], HR: [1.53, -0.115, 0.0], HL: [1.53, 0.115, 0.0]}
final:
  position: [1.72, 0.0, 0.29]
  rpy: [0.0, 0.0, 0.0]
  linear_velocity: [0.0, 0.0, 0.0]
  angular_velocity: [0.0, 0.0, 0.0]
  feet:
    FR: [1.91, -0.115, 0.0]
    FL: [1.91, 0.115, 0.0]
    HR: [1.53, -0.115, 0.0]
    HL: [1.53, 0.115, 0.0]
terrain:
  ground_height: 0.0
gravity: [0.0, 0.0, -9.81]
options:
  ellipsoid: false
  time_step: 0.01
  friction: 0.6
  consensus_iterations: 3
  # As trot_walk.yaml (the same gait): there the MPC flew the trot tilted up to 23 deg (min up
  # 0.92) when the WBD tracked CEN's angular momentum with the planner's 1e3, within 16 deg with
  # 1e2 (flight_trot). This 5 s trot flew within 15 deg either way.
  wholebody_tracking:
    angular_momentum: 100
