# Zero-gravity body reorientation ("inertia shaping"), Unitree A1 (the robot of the paper's Fig. 5).
# From the paper (Sec. V-A, Fig. 5, Table I): starting from a stationary configuration the trunk
# turns 90 deg within 2 s with no gravity and no contacts, so only limb motion can turn it; this is
# the one example that enables the equimomental ellipsoid in CEN. Chosen here: the turn is about
# the vertical (yaw) axis; the start is the nominal standing configuration (base 0.30 m, feet under the hips at x = +-0.183, y = +-0.132 (hip y 0.047 + thigh offset 0.085)),
# floating; the final base position is left free (with zero momentum the CoM cannot move, so the
# base ends where the limb configuration puts it); the robot is at rest at the end.
name: zero_g_reorientation_a1
description: 90 deg yaw reorientation in zero gravity, limbs only
robot: a1
duration: 2.0
contacts:            # no leg ever touches anything
  FR: []
  FL: []
  HR: []
  HL: []
initial:
  position: [0.0, 0.0, 0.30]
  rpy: [0.0, 0.0, 0.0]
  feet:
    FR: [0.183, -0.132, 0.0]
    FL: [0.183, 0.132, 0.0]
    HR: [-0.183, -0.132, 0.0]
    HL: [-0.183, 0.132, 0.0]
final:
  rpy: [0.0, 0.0, 1.5707963267948966]
  linear_velocity: [0.0, 0.0, 0.0]
  angular_velocity: [0.0, 0.0, 0.0]
terrain:
  ground: false      # nothing to touch
gravity: [0.0, 0.0, 0.0]
options:
  ellipsoid: true           # Sec. III-C / Table I: inertia shaping needs the ellipsoid variables
  time_step: 0.01           # Sec. V-A
  friction: 0.6             # unused: no contacts
  consensus_iterations: 3   # Sec. V-A
  # The WBD turns the trunk by moving its legs off CEN's feet: in the first iteration, whose CEN
  # has no whole-body feedback, it tracks CEN's swing feet loosely; from iteration 2 CEN's feet
  # are the WBD's own and the planner's 1e4 holds them together (zero_g_reorientation.yaml).
  # The A1 takes 1e3 here: of the weights tried it leaves the lowest EE residual (docs/RESULTS.md,
  # "Reading the numbers").
  first_iteration_tracking:
    feet_swing: 1000
