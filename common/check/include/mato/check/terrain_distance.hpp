#pragma once
// Contract: signed distance of a foot sphere to the terrain, the solids the simulator collides
// with (motion::terrain_distance): on a face the distance along its normal (on an incline of
// angle a the sphere touches at a vertical gap of r / cos(a)), beside the edge of a gap, box or
// ramp the distance to that edge. `supported`: whether terrain is under the centre (a stance
// or landing foot needs it; a swing foot over a gap can still clip the gap's rim).
#include "mato/core/types.hpp"
#include "mato/motion/terrain.hpp"

namespace mato::check {

struct SurfaceDistance {
  bool supported = false;
  double distance = 0.0;  // m, distance of the centre to the terrain - radius; < 0 = penetration
  Vec3 normal = Vec3::UnitZ();  // unit, from the nearest terrain point to the centre
};

SurfaceDistance sphere_distance(const motion::Terrain& terrain, const Vec3& centre, double radius);

}  // namespace mato::check
