# "Parkour", Unitree A1: crossing a large gap over inclined surfaces with hopping gaits in
# 2.4 s (paper Sec. V-A, Fig. 1 top, Table I). From the paper: the contact sequence, its timings
# and the terrain map are given by hand, and each landing on an inclined surface is imposed as an
# intermediate state. The paper prints no numbers for any of these; chosen here:
#  - terrain: flat ground; a 15 deg ramp up over x in [0.40, 0.90] m (top 0.134 m at the edge);
#    a 0.40 m gap over x in [0.90, 1.30] m; a 15 deg ramp down over x in [1.30, 1.80] m; flat
#    ground after. Ramps are 1 m wide (|y| <= 0.5).
#  - gait: four hops with all four legs together (pronking): stance 0-0.40 s, flight 0.40-0.65 s
#    onto ramp 1, stance 0.65-1.05 s, flight 1.05-1.45 s over the gap onto ramp 2, stance
#    1.45-1.85 s, flight 1.85-2.05 s onto the flat, stance 2.05-2.40 s to come to rest.
#  - landing poses (waypoints at the touchdowns 0.65 s and 1.45 s): trunk pitched with the ramp,
#    legs perpendicular to it at the nominal length, centred 0.65 m and 1.55 m along x, so all four
#    feet land on the ramp (hips at x = +-0.183, feet at y = +-0.132, base 0.30 m).
name: parkour_a1
description: pronking hops over a 0.4 m gap via two 15 deg ramps
robot: a1
duration: 2.4
contacts:            # stance intervals [start, end] in s, per leg (all legs together)
  FR: [[0.0, 0.4], [0.65, 1.05], [1.45, 1.85], [2.05, 2.4]]
  FL: [[0.0, 0.4], [0.65, 1.05], [1.45, 1.85], [2.05, 2.4]]
  HR: [[0.0, 0.4], [0.65, 1.05], [1.45, 1.85], [2.05, 2.4]]
  HL: [[0.0, 0.4], [0.65, 1.05], [1.45, 1.85], [2.05, 2.4]]
initial:
  position: [0.0, 0.0, 0.30]
  rpy: [0.0, 0.0, 0.0]
  feet:
    FR: [0.183, -0.132, 0.0]
    FL: [0.183, 0.132, 0.0]
    HR: [-0.183, -0.132, 0.0]
    HL: [-0.183, 0.132, 0.0]
waypoints:
  - time: 0.65       # touchdown on ramp 1 (nose up)
    position: [0.5724, 0.0, 0.3568]
    rpy: [0.0, -0.2617993877991494, 0.0]
    feet:
      FR: [0.8268, -0.132, 0.1144]
      FL: [0.8268, 0.132, 0.1144]
      HR: [0.4732, -0.132, 0.0196]
      HL: [0.4732, 0.132, 0.0196]
  - time: 1.45       # touchdown on ramp 2 (nose down)
    position: [1.6276, 0.0, 0.3568]
    rpy: [0.0, 0.2617993877991494, 0.0]
    feet:
      FR: [1.7268, -0.132, 0.0196]
      FL: [1.7268, 0.132, 0.0196]
      HR: [1.3732, -0.132, 0.1144]
      HL: [1.3732, 0.132, 0.1144]
final:
  position: [2.15, 0.0, 0.30]
  rpy: [0.0, 0.0, 0.0]
  linear_velocity: [0.0, 0.0, 0.0]
  angular_velocity: [0.0, 0.0, 0.0]
terrain:
  ground_height: 0.0
  inclines:
    - x: [0.40, 0.90]            # ramp 1: z = tan(15 deg) (x - 0.40)
      y: [-0.5, 0.5]
      origin: [0.40, 0.0, 0.0]
      angle: 0.2617993877991494
      heading: 0.0
    - x: [1.30, 1.80]            # ramp 2: z = tan(15 deg) (1.80 - x)
      y: [-0.5, 0.5]
      origin: [1.80, 0.0, 0.0]
      angle: 0.2617993877991494
      heading: 3.141592653589793
  gaps:
    - x: [0.90, 1.30]
      y: [-2.0, 2.0]
gravity: [0.0, 0.0, -9.81]
options:
  ellipsoid: false
  time_step: 0.01
  friction: 0.6
  consensus_iterations: 3
  # The hops onto and off the inclines need the feet further from the hips and more push than
  # a jump in place (the centroidal defaults: box 0.15 x 0.10 x 0.10 m, 2 x body weight per foot).
  kinematic_box: [0.225, 0.10, 0.15]
  max_normal_force: 3.0
