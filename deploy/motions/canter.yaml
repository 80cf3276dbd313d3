# Rotary canter, Mini Cheetah (paper Sec. V-A, Fig. 1 bottom, Fig. 4, Table I: a 1 s clip,
# seeded in the paper from re-targeted dog motion capture; no timings are printed).
# Chosen here: a rotary footfall sequence HL -> HR -> FR -> FL (the footfalls go round the body),
# stride 0.5 s, each leg in stance 0.2 s (duty factor 0.4), touchdowns 0.06 s apart within a
# stride in the order HL, HR, FR, FL with offsets 0, 0.06, 0.16, 0.22 s, and one 0.08 s flight per
# stride after FL lifts off. The clip starts 0.1 s into a stride, running at 1 m/s on flat ground:
# HL and HR are in stance at t = 0, FR is about to land and FL is mid-swing. Each foot sweeps
# 0.2 m under its hip (hips at x = +-0.19, feet at y = +-0.115, base 0.29 m); the initial feet follow from that.
name: canter
description: rotary canter at 1 m/s, two strides in 1 s
robot: mini_cheetah
duration: 1.0
contacts:            # stance intervals [start, end] in s, per leg
  FR: [[0.06, 0.26], [0.56, 0.76]]
  FL: [[0.12, 0.32], [0.62, 0.82]]
  HR: [[0.0, 0.16], [0.46, 0.66], [0.96, 1.0]]
  HL: [[0.0, 0.1], [0.4, 0.6], [0.9, 1.0]]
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
final:               # velocity and footholds left free
  position: [1.0, 0.0, 0.29]
  rpy: [0.0, 0.0, 0.0]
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
