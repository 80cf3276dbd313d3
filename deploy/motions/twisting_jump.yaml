# 180 deg twisting jump, Mini Cheetah (paper Sec. V-A and V-B, Figs. 6-8; the hardware experiment).
# Timing from the paper: takeoff (all four legs in stance) 0-0.3 s, aerial 0.3-0.7 s, landing
# 0.7-1.0 s; the goal is a yaw of pi after landing. Chosen here (the paper is silent): the jump is
# in place on flat ground, from and back to the nominal stand (base 0.29 m, feet under the hips at
# x = +-0.19, y = +-0.115), at rest at the end. Friction 0.6 (the MPC of robots.md uses 0.4 online).
name: twisting_jump
description: 180 deg yaw twisting jump in place
robot: mini_cheetah
duration: 1.0
contacts:            # stance intervals [start, end] in s, per leg
  FR: [[0.0, 0.3], [0.7, 1.0]]
  FL: [[0.0, 0.3], [0.7, 1.0]]
  HR: [[0.0, 0.3], [0.7, 1.0]]
  HL: [[0.0, 0.3], [0.7, 1.0]]
initial:
  position: [0.0, 0.0, 0.29]
  rpy: [0.0, 0.0, 0.0]
  feet:
    FR: [0.19, -0.115, 0.0]
    FL: [0.19, 0.115, 0.0]
    HR: [-0.19, -0.115, 0.0]
    HL: [-0.19, 0.115, 0.0]
final:               # feet left free: the planner picks the landing footholds
  position: [0.0, 0.0, 0.29]
  rpy: [0.0, 0.0, 3.141592653589793]
  linear_velocity: [0.0, 0.0, 0.0]
  angular_velocity: [0.0, 0.0, 0.0]
terrain:
  ground_height: 0.0
gravity: [0.0, 0.0, -9.81]
options:
  ellipsoid: false          # Sec. III-C: only the inertia-shaping example uses the ellipsoid
  time_step: 0.01           # Sec. V-A: universal 0.01 s
  friction: 0.6
  consensus_iterations: 3   # Sec. V-A: 3 alternating iterations for all examples
