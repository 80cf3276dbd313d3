#include "mato/motion/terrain.hpp"

#include <cmath>

#include "mato/core/error.hpp"

namespace mato::motion {

double TerrainIncline::height_at(double x, double y) const {
  const double along = (x - origin.x()) * std::cos(heading) + (y - origin.y()) * std::sin(heading);
  return origin.z() + std::tan(angle) * along;
}

Vec3 TerrainIncline::normal() const {
  return Vec3(-std::sin(angle) * std::cos(heading), -std::sin(angle) * std::sin(heading),
              std::cos(angle));
}

Terrain Terrain::flat(double height) {
  Terrain terrain;
  terrain.ground_height = height;
  return terrain;
}

Terrain Terrain::none() {
  Terrain terrain;
  terrain.has_ground = false;
  return terrain;
}

TerrainPoint Terrain::at(double x, double y) const {
  TerrainPoint best;
  const auto offer = [&best](double height, const Vec3& normal) {
    if (!best.supported || height > best.height) best = TerrainPoint{true, height, normal};
  };
  if (has_ground) {
    bool in_gap = false;
    for (const TerrainGap& gap : gaps) in_gap = in_gap || gap.area.contains(x, y);
    if (!in_gap) offer(ground_height, Vec3::UnitZ());
  }
  for (const TerrainBox& box : boxes) {
    if (box.area.contains(x, y)) offer(box.height, Vec3::UnitZ());
  }
  for (const TerrainIncline& incline : inclines) {
    if (incline.area.contains(x, y)) offer(incline.height_at(x, y), incline.normal());
  }
  return best;
}

Eigen::Vector2d Terrain::height_gradient(double x, double y) const {
  const TerrainPoint point = at(x, y);
  if (!point.supported) return Eigen::Vector2d::Zero();
  // The surface z = h(x, y) has normal proportional to (-dh/dx, -dh/dy, 1).
  return Eigen::Vector2d(-point.normal.x() / point.normal.z(),
                         -point.normal.y() / point.normal.z());
}

Vec3 Terrain::foot_center(double x, double y, double radius) const {
  const TerrainPoint point = at(x, y);
  ensure(point.supported, "terrain: no support at (x, y) = ({}, {}) for a foot to rest on", x, y);
  return Vec3(x, y, point.height) + radius * point.normal;
}

}  // namespace mato::motion
