#pragma once
// The terrain of a MotionSpec as solid primitives for a collision engine, built so that the
// highest solid surface above every (x, y) is exactly motion::Terrain::height(x, y):
//   * ground without gaps: a half-space below ground_height;
//   * ground with gaps: the plane minus the gap rectangles, tiled into axis-aligned boxes
//     (a grid on the gaps' edges; cells inside a gap are left out);
//   * boxes: blocks with vertical sides from their top face down `depth`;
//   * inclines: prisms with vertical sides over their rectangle, the tilted plane on top and a
//     flat bottom `depth` below its lowest corner (any heading, exactly the rectangle).
// Pure geometry: no collision engine involved, so it can be checked against Terrain directly.
#include <array>
#include <optional>
#include <vector>

#include "mato/core/types.hpp"
#include "mato/motion/terrain.hpp"

namespace mato::sim {

struct SolidBox {
  Vec3 center = Vec3::Zero();
  Vec3 half_extents = Vec3::Zero();
};

// Top face corners in the order (x_min, y_min), (x_max, y_min), (x_max, y_max), (x_min, y_max)
// of its rectangle; the bottom face is flat at z = bottom.
struct SolidPrism {
  std::array<Vec3, 4> top;
  double bottom = 0.0;
  Vec3 normal = Vec3::UnitZ();  // of the top face, pointing up
};

struct TerrainSolids {
  std::optional<double> half_space;  // z <= this everywhere
  std::vector<SolidBox> boxes;
  std::vector<SolidPrism> prisms;
  int size() const { return (half_space ? 1 : 0) + static_cast<int>(boxes.size() + prisms.size()); }
};

// depth > 0: how far the solids reach below their surfaces; extent: half-size of the tiled
// ground when it has gaps.
TerrainSolids terrain_solids(const motion::Terrain& terrain, double depth, double extent);

// Highest solid top at (x, y); -infinity where no solid covers the point (the union of the
// solids, for checking against Terrain::height).
double solids_height(const TerrainSolids& solids, double x, double y);

}  // namespace mato::sim
