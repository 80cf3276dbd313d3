# Trot, Mini Cheetah. The paper names the trot as an input motion (Sec. II) but gives no timings;
# everything here is chosen: 0.1 s four-leg stance to start, then the diagonal pairs FR+HL and
# FL+HR alternate with 0.2 s swings (no flight phase, duty factor 0.5), then 0.1 s four-leg stance
# to end, 1.2 s in all. The body advances 0.4 m (about 0.33 m/s) on flat ground; footholds are
# left to the planner. Nominal stand: base 0.29 m, feet under the hips at x = +-0.19, y = +-0.115.
name: trot
description: walking trot, 0.4 m forward in 1.2 s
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
final:               # velocity left free: the gait may end still moving
  position: [0.4, 0.0, 0.29]
  rpy: [0.0, 0.0, 0.0]
terrain:
  ground_height: 0.0
gravity: [0.0, 0.0, -9.81]
options:
  ellipsoid: false
  time_step: 0.01
  friction: 0.6
  consensus_iterations: 3
