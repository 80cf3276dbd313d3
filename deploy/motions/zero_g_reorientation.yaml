# Zero-gravity body reorientation ("inertia shaping"), Mini Cheetah.
# From the paper (Sec. V-A, Fig. 5, Table I): starting from a stationary configuration the trunk
# turns 90 deg within 2 s with no gravity and no contacts, so only limb motion can turn it; this is
# the one example that enables the equimomental ellipsoid in CEN. Chosen here: the turn is about
# the vertical (yaw) axis; the start is the nominal standing configuration (base 0.29 m, feet under the hips at x = +-0.19, y = +-0.115),
# floating; the final base position is left free (with zero momentum the CoM cannot move, so the
# base ends where the limb configuration puts it); the robot is at rest at the end.
name: zero_g_reorientation
description: 90 deg yaw reorientation in zero gravity, limbs only
robot: mini_cheetah
duration: 2.0
contacts:            # no leg ever touches anything
  FR: []
  FL: []
  HR: []
  HL: []
initial:
  position: [0.0, 0.0, 0.29]
  rpy: [0.0, 0.0, 0.0]
  feet:
    FR: [0.19, -0.115, 0.0]
    FL: [0.19, 0.115, 0.0]
    HR: [-0.19, -0.115, 0.0]
    HL: [-0.19, 0.115, 0.0]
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
  # The WBD turns the trunk by moving its legs off CEN's feet. In the first iteration CEN has no
  # whole-body feedback and its swing feet say nothing of how the legs turn the body: tracking
  # them loosely (100) lets the WBD find its own turn; from iteration 2 CEN's feet are the WBD's
  # own, and the planner's 1e4 holds the two together (EE residual 4.9 instead of 18.7, turn 82.0
  # deg instead of 81.6; 1e3 throughout: 18.7; 1e4 throughout: turns 58 deg; docs/consensus.md).
  first_iteration_tracking:
    feet_swing: 100
  # With nothing to stand on, CEN's foot box only stands for the legs' reach; the planner's
  # (0.15, 0.10, 0.10) m kept CEN's feet far from where the WBD swings them to turn (EE residual
  # 63 instead of 18 after 3 iterations).
  kinematic_box: [0.40, 0.29, 0.32]
