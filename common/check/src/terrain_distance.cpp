#include "mato/check/terrain_distance.hpp"

#include "mato/motion/terrain_distance.hpp"

namespace mato::check {

SurfaceDistance sphere_distance(const motion::Terrain& terrain, const Vec3& centre, double radius) {
  const motion::TerrainDistance solid = motion::terrain_distance(terrain, centre);
  SurfaceDistance out;
  out.supported = terrain.at(centre.x(), centre.y()).supported;
  out.distance = solid.distance - radius;
  out.normal = solid.direction;
  return out;
}

}  // namespace mato::check
