#pragma once
// Distance of a point to the terrain as a solid: the ground slab (z <= ground_height outside the
// gaps), and one column per box and incline (its top face over its rectangle, walls straight
// down), the same solids the simulator collides with. A foot sphere of radius r at c touches
// the terrain when terrain_distance(c).distance = r, wherever it is: above a flat patch, on a
// ramp, or grazing the edge of a gap or a box, where the distance to the surface under the
// centre alone would miss the edge.
#include "mato/core/types.hpp"
#include "mato/motion/terrain.hpp"

namespace mato::motion {

struct TerrainDistance {
  // Signed: > 0 outside every solid (the Euclidean distance to the nearest), < 0 below the
  // supporting surface (minus the depth along its normal). +infinity when there is no terrain.
  double distance = 0.0;
  // Unit direction from the nearest surface point to the point (the surface normal on a face,
  // the direction away from an edge or corner): the gradient of `distance`.
  Vec3 direction = Vec3::UnitZ();
  Vec3 closest = Vec3::Zero();  // that surface point, m
};

TerrainDistance terrain_distance(const Terrain& terrain, const Vec3& point);

}  // namespace mato::motion
