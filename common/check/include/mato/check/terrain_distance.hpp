#pragma once
// Contract: signed distance of a foot sphere to the terrain surface below its centre.
// Why not the vertical gap: on an incline of angle a the sphere touches the plane when the
// perpendicular distance of its centre is the radius, i.e. at a vertical gap of r / cos(a).
// The surface is the plane (ground, box top or incline) that supports the point under the
// centre; the distance to that plane is exact for planes and approximate within a radius of a
// box edge. Where nothing supports the point (a gap, or no terrain) there is no floor:
// `supported` is false and the distance is +infinity.
#include "mato/core/types.hpp"
#include "mato/motion/terrain.hpp"

namespace mato::check {

struct SurfaceDistance {
  bool supported = false;
  double distance = 0.0;       // m, n . (centre - surface point) - radius; < 0 = penetration
  Vec3 normal = Vec3::UnitZ(); // unit outward surface normal
};

SurfaceDistance sphere_distance(const motion::Terrain& terrain, const Vec3& centre, double radius);

}  // namespace mato::check
