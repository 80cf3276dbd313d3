#pragma once
// The terrain a motion happens on, queried by the planner (h_terrain of eq. 3k, the contact
// normal of 3g-3h), the simulator and the MPC.
//
// Model: an optional flat ground plane at `ground_height`, with rectangular `gaps` cut out of it,
// plus rectangular `boxes` (flat tops) and `inclines` (tilted planes) standing on it. The surface
// at (x, y) is the highest of the surfaces covering that point; gaps remove only the ground, so a
// box or incline placed over a gap still supports a foot. Where nothing covers the point there is
// no support: height() is -infinity and normal() is +z. Rectangles are closed, [min, max].
#include <limits>
#include <vector>

#include "mato/core/types.hpp"

namespace mato::motion {

struct Rectangle {
  double x_min = 0.0, x_max = 0.0;  // m
  double y_min = 0.0, y_max = 0.0;  // m
  bool contains(double x, double y) const {
    return x >= x_min && x <= x_max && y >= y_min && y <= y_max;
  }
  bool operator==(const Rectangle&) const = default;
};

// A block whose top face is flat at `height`.
struct TerrainBox {
  Rectangle area;
  double height = 0.0;  // m, z of the top face
  bool operator==(const TerrainBox&) const = default;
};

// A plane through `origin` rising at `angle` (rad, |angle| < pi/2) along the horizontal direction
// `heading` (rad from +x): z = origin.z + tan(angle) * ((x - ox) cos(heading) + (y - oy)
// sin(heading)). Its normal is (-sin(angle) cos(heading), -sin(angle) sin(heading), cos(angle)).
struct TerrainIncline {
  Rectangle area;
  Vec3 origin = Vec3::Zero();  // m
  double angle = 0.0;          // rad
  double heading = 0.0;        // rad
  double height_at(double x, double y) const;
  Vec3 normal() const;
  bool operator==(const TerrainIncline&) const = default;
};

// A hole in the ground plane.
struct TerrainGap {
  Rectangle area;
  bool operator==(const TerrainGap&) const = default;
};

struct TerrainPoint {
  bool supported = false;
  double height = -std::numeric_limits<double>::infinity();  // m
  Vec3 normal = Vec3::UnitZ();                               // unit, pointing out of the surface
};

struct Terrain {
  bool has_ground = true;
  double ground_height = 0.0;  // m
  std::vector<TerrainBox> boxes;
  std::vector<TerrainIncline> inclines;
  std::vector<TerrainGap> gaps;

  static Terrain flat(double height = 0.0);
  static Terrain none();  // no surface anywhere (e.g. zero-gravity motions)

  TerrainPoint at(double x, double y) const;
  double height(double x, double y) const { return at(x, y).height; }
  Vec3 normal(double x, double y) const { return at(x, y).normal; }
  bool supported(double x, double y) const { return at(x, y).supported; }
  // (dh/dx, dh/dy) of the supporting surface, zero where unsupported.
  Eigen::Vector2d height_gradient(double x, double y) const;
  // Centre of a foot sphere of `radius` whose contact point is the surface point above (x, y):
  // (x, y, height) + radius * normal. Throws mato::Error where there is no support.
  Vec3 foot_center(double x, double y, double radius) const;

  bool operator==(const Terrain&) const = default;
};

}  // namespace mato::motion
