#include "mato/sim/terrain_solids.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mato/core/error.hpp"

namespace mato::sim {

namespace {

using motion::Rectangle;

void check_rectangle(const Rectangle& r, const char* what, std::size_t index) {
  ensure(std::isfinite(r.x_min) && std::isfinite(r.x_max) && std::isfinite(r.y_min) &&
             std::isfinite(r.y_max) && r.x_min < r.x_max && r.y_min < r.y_max,
         "terrain: {}[{}] has an empty or non-finite rectangle x [{}, {}], y [{}, {}]", what, index,
         r.x_min, r.x_max, r.y_min, r.y_max);
}

// Sorted, unique edges of the gaps along one axis, clipped into (-extent, extent) and bracketed.
std::vector<double> grid_lines(const std::vector<motion::TerrainGap>& gaps, double extent,
                               bool along_x) {
  std::vector<double> lines{-extent, extent};
  for (const motion::TerrainGap& gap : gaps) {
    const double lo = along_x ? gap.area.x_min : gap.area.y_min;
    const double hi = along_x ? gap.area.x_max : gap.area.y_max;
    for (double v : {lo, hi}) {
      if (v > -extent && v < extent) lines.push_back(v);
    }
  }
  std::sort(lines.begin(), lines.end());
  lines.erase(std::unique(lines.begin(), lines.end()), lines.end());
  return lines;
}

bool inside_any_gap(const std::vector<motion::TerrainGap>& gaps, double x, double y) {
  return std::any_of(gaps.begin(), gaps.end(),
                     [&](const motion::TerrainGap& g) { return g.area.contains(x, y); });
}

void add_tiled_ground(const motion::Terrain& terrain, double depth, double extent,
                      TerrainSolids& out) {
  const std::vector<double> xs = grid_lines(terrain.gaps, extent, true);
  const std::vector<double> ys = grid_lines(terrain.gaps, extent, false);
  const double top = terrain.ground_height;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    // Merge consecutive solid cells of a column into one box.
    std::size_t j = 0;
    while (j + 1 < ys.size()) {
      const double cx = 0.5 * (xs[i] + xs[i + 1]);
      if (inside_any_gap(terrain.gaps, cx, 0.5 * (ys[j] + ys[j + 1]))) {
        ++j;
        continue;
      }
      std::size_t k = j + 1;
      while (k + 1 < ys.size() && !inside_any_gap(terrain.gaps, cx, 0.5 * (ys[k] + ys[k + 1]))) ++k;
      SolidBox box;
      box.center = Vec3(cx, 0.5 * (ys[j] + ys[k]), top - 0.5 * depth);
      box.half_extents = Vec3(0.5 * (xs[i + 1] - xs[i]), 0.5 * (ys[k] - ys[j]), 0.5 * depth);
      out.boxes.push_back(box);
      j = k;
    }
  }
}

}  // namespace

TerrainSolids terrain_solids(const motion::Terrain& terrain, double depth, double extent) {
  ensure(std::isfinite(depth) && depth > 0.0, "terrain solids: depth must be > 0, got {}", depth);
  ensure(std::isfinite(extent) && extent > 0.0, "terrain solids: extent must be > 0, got {}",
         extent);
  ensure(std::isfinite(terrain.ground_height), "terrain: ground_height must be finite");
  TerrainSolids out;
  if (terrain.has_ground) {
    for (std::size_t i = 0; i < terrain.gaps.size(); ++i)
      check_rectangle(terrain.gaps[i].area, "gaps", i);
    if (terrain.gaps.empty()) {
      out.half_space = terrain.ground_height;
    } else {
      add_tiled_ground(terrain, depth, extent, out);
    }
  }
  for (std::size_t i = 0; i < terrain.boxes.size(); ++i) {
    const motion::TerrainBox& b = terrain.boxes[i];
    check_rectangle(b.area, "boxes", i);
    ensure(std::isfinite(b.height), "terrain: boxes[{}].height must be finite", i);
    // Down to `depth` below the lower of its top and the ground, so it stands on the ground.
    const double bottom =
        std::min(b.height, terrain.has_ground ? terrain.ground_height : b.height) - depth;
    SolidBox box;
    box.center = Vec3(0.5 * (b.area.x_min + b.area.x_max), 0.5 * (b.area.y_min + b.area.y_max),
                      0.5 * (b.height + bottom));
    box.half_extents = Vec3(0.5 * (b.area.x_max - b.area.x_min),
                            0.5 * (b.area.y_max - b.area.y_min), 0.5 * (b.height - bottom));
    out.boxes.push_back(box);
  }
  for (std::size_t i = 0; i < terrain.inclines.size(); ++i) {
    const motion::TerrainIncline& incline = terrain.inclines[i];
    check_rectangle(incline.area, "inclines", i);
    ensure(incline.origin.allFinite() && std::isfinite(incline.angle) &&
               std::isfinite(incline.heading) && std::abs(incline.angle) < 0.5 * M_PI,
           "terrain: inclines[{}] needs a finite origin, heading and |angle| < pi/2", i);
    const Rectangle& r = incline.area;
    SolidPrism prism;
    const std::array<std::array<double, 2>, 4> corners{
        {{r.x_min, r.y_min}, {r.x_max, r.y_min}, {r.x_max, r.y_max}, {r.x_min, r.y_max}}};
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < 4; ++c) {
      const double x = corners[c][0];
      const double y = corners[c][1];
      prism.top[c] = Vec3(x, y, incline.height_at(x, y));
      lowest = std::min(lowest, prism.top[c].z());
    }
    const double floor = terrain.has_ground ? std::min(lowest, terrain.ground_height) : lowest;
    prism.bottom = floor - depth;
    prism.normal = incline.normal();
    out.prisms.push_back(prism);
  }
  return out;
}

double solids_height(const TerrainSolids& solids, double x, double y) {
  double best = -std::numeric_limits<double>::infinity();
  if (solids.half_space) best = *solids.half_space;
  for (const SolidBox& b : solids.boxes) {
    if (std::abs(x - b.center.x()) <= b.half_extents.x() &&
        std::abs(y - b.center.y()) <= b.half_extents.y())
      best = std::max(best, b.center.z() + b.half_extents.z());
  }
  for (const SolidPrism& p : solids.prisms) {
    const Vec3& lo = p.top[0];
    const Vec3& hi = p.top[2];
    if (x < lo.x() || x > hi.x() || y < lo.y() || y > hi.y()) continue;
    // The top is the plane through corner 0 with normal n: n . (p - top0) = 0.
    const double z =
        lo.z() - (p.normal.x() * (x - lo.x()) + p.normal.y() * (y - lo.y())) / p.normal.z();
    best = std::max(best, z);
  }
  return best;
}

}  // namespace mato::sim
