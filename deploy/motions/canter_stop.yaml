# Rotary canter to a stand, Mini Cheetah: the two strides of canter.yaml (the paper's 1 s clip,
# Sec. V-A, which ends mid-stride at 1 m/s), then a stop. The third stride's footfalls land as
# in a canter (HL 0.90, HR 0.96, FR 1.06, FL 1.12 s) and every foot stays down until the end,
# 0.4 s of four-foot stance to brake from 1 m/s (2.5 m/s^2, under the 0.6 friction's 5.9) and
# stand. This is the canter that is flown (a controller cannot stand a robot that a plan leaves
# running with two feet down); canter.yaml stays the Table I clip.
name: canter_stop
description: rotary canter at 1 m/s, two strides, then a stop to a stand
robot: mini_cheetah
duration: 1.5
contacts:            # stance intervals [start, end] in s, per leg
  FR: [[0.06, 0.26], [0.56, 0.76], [1.06, 1.5]]
  FL: [[0.12, 0.32], [0.62, 0.82], [1.12, 1.5]]
  HR: [[0.0, 0.16], [0.46, 0.66], [0.96, 1.5]]
  HL: [[0.0, 0.1], [0.4, 0.6], [0.9, 1.5]]
  # flight: 0.32-0.40 s and 0.82-0.90 s
initial:
  position: [0.0, 0.0, 0.29]
  rpy: [0.0, 0.0, 0.0]
  linear_velocity: [1.0, 0.0, 0.0]
  feet:
    FR: [0.23, -0.115, 0.05]     # late swing (70 %), lands at t = 0.06 s
    FL: [0.17, 0.115, 0.06]     # 40 % into its swing, lands at t = 0.12 s
    HR: [-0.13, -0.115, 0.0]     # stance since t = -0.04 s
    HL: [-0.19, 0.115, 0.0]     # mid stance
final:               # footholds left free: the planner picks where the stop lands
  position: [1.2, 0.0, 0.29]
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
  # From iteration 2 CEN's swing feet are the WBD's own (CEN tracks them), so the WBD holds them
  # tighter than the planner's 1e4 of the first iteration: each later WBD solve then moves less
  # from the previous one and the EE residual is lower. A weight tuned for this motion (the
  # figures it was chosen by: docs/RESULTS.md, "Measurements moved from the library pages").
  wholebody_tracking:
    feet_swing: 30000
  first_iteration_tracking:
    feet_swing: 10000
