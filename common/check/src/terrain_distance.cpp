#include "mato/check/terrain_distance.hpp"

#include <limits>

namespace mato::check {

SurfaceDistance sphere_distance(const motion::Terrain& terrain, const Vec3& centre, double radius) {
  const motion::TerrainPoint point = terrain.at(centre.x(), centre.y());
  SurfaceDistance out;
  out.normal = point.normal;
  out.supported = point.supported;
  if (!point.supported) {
    out.distance = std::numeric_limits<double>::infinity();
    return out;
  }
  // centre - (x, y, h) is vertical, so its projection on the normal is n_z (z - h).
  out.distance = point.normal.z() * (centre.z() - point.height) - radius;
  return out;
}

}  // namespace mato::check
