# Rotary canter from a stand to a stand, Mini Cheetah: the footfalls of canter.yaml (HL -> HR ->
# FR -> FL, stride 0.5 s, stance 0.2 s, touchdowns 0.06 s apart, one 0.08 s flight per stride)
# started from rest, so that it can be flown without mato-sim's flying start (on the robot, or on
# the state estimator in a campaign). All four feet stand from t = 0; each leg's first lift-off
# is its canter lift-off 0.3 s later (HL 0.40, HR 0.46, FR 0.56, FL 0.62 s), which leaves the
# body 0.4-0.6 s of four-foot stance to lean into the first stride. Two strides follow, then the
# third stride's touchdowns (HL 1.70, HR 1.76, FR 1.86, FL 1.92 s) stay down to the end: 0.38-
# 0.6 s of braking to rest. The speed in between is CEN's choice (0.6-0.95 m/s in the strides);
# 1.3 m forward in 2.3 s. The yaw is free until the end: the rotary footfalls turn the plan 15 deg
# in the first stride, it runs the strides at about 10 deg and turns back to 0 at the stop.
name: canter_from_rest
description: rotary canter from a stand, two strides at up to 0.95 m/s, then a stop to a stand
robot: mini_cheetah
duration: 2.3
contacts:
  FR: [[0.0, 0.56], [0.86, 1.06], [1.36, 1.56], [1.86, 2.3]]
  FL: [[0.0, 0.62], [0.92, 1.12], [1.42, 1.62], [1.92, 2.3]]
  HR: [[0.0, 0.46], [0.76, 0.96], [1.26, 1.46], [1.76, 2.3]]
  HL: [[0.0, 0.40], [0.70, 0.90], [1.20, 1.40], [1.70, 2.3]]
initial:
  position: [0.0, 0.0, 0.29]
  rpy: [0.0, 0.0, 0.0]
  feet:
    FR: [0.19, -0.115, 0.0]
    FL: [0.19, 0.115, 0.0]
    HR: [-0.19, -0.115, 0.0]
    HL: [-0.19, 0.115, 0.0]
final:
  position: [1.3, 0.0, 0.29]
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
  # canter.yaml's swing-foot weights (a weight tuned for the canter, docs/RESULTS.md).
  wholebody_tracking:
    feet_swing: 30000
  first_iteration_tracking:
    feet_swing: 10000
