#include "mato/motion/terrain_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mato::motion {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The top face of a column: z = a + b . (x, y) over `area`.
struct Column {
  Rectangle area;
  double a = 0.0;
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  double top(const Eigen::Vector2d& xy) const { return a + b.dot(xy); }
};

void offer(TerrainDistance& best, const Vec3& point, const Vec3& closest) {
  const Vec3 d = point - closest;
  const double n = d.norm();
  if (n >= best.distance) return;
  best.distance = n;
  best.closest = closest;
  if (n > 0.0) best.direction = d / n;
}

// Squared distance from `point` to the column over the top-face point at xy: horizontal offset
// plus the height above the face (a point beside a wall is as far as the wall).
double column_cost(const Column& c, const Vec3& point, const Eigen::Vector2d& xy) {
  const double above = std::max(0.0, point.z() - c.top(xy));
  return (point.head<2>() - xy).squaredNorm() + above * above;
}

Vec3 column_point(const Column& c, const Vec3& point, const Eigen::Vector2d& xy) {
  return Vec3(xy.x(), xy.y(), std::min(point.z(), c.top(xy)));
}

// The cost along one edge of the rectangle is convex in the edge parameter: golden-section
// search finds its minimum to well below a micrometre.
Eigen::Vector2d closest_on_edge(const Column& c, const Vec3& point, const Eigen::Vector2d& from,
                                const Eigen::Vector2d& to) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = 0.0, hi = 1.0;
  const auto at = [&](double t) { return from + t * (to - from); };
  double t1 = hi - g * (hi - lo), t2 = lo + g * (hi - lo);
  double f1 = column_cost(c, point, at(t1)), f2 = column_cost(c, point, at(t2));
  for (int i = 0; i < 60; ++i) {
    if (f1 < f2) {
      hi = t2;
      t2 = t1;
      f2 = f1;
      t1 = hi - g * (hi - lo);
      f1 = column_cost(c, point, at(t1));
    } else {
      lo = t1;
      t1 = t2;
      f1 = f2;
      t2 = lo + g * (hi - lo);
      f2 = column_cost(c, point, at(t2));
    }
  }
  return at(0.5 * (lo + hi));
}

// A point whose (x, y) lies in the column's rectangle is above its face (distance along the
// face normal when the foot of that normal stays on the face) or inside (minus the depth); one
// beside it is nearest to a wall, an edge or a corner of the top face.
void offer_column(TerrainDistance& best, const Column& c, const Vec3& point) {
  const Eigen::Vector2d xy = point.head<2>();
  const Rectangle& r = c.area;
  const Eigen::Vector2d nearest(std::clamp(xy.x(), r.x_min, r.x_max),
                                std::clamp(xy.y(), r.y_min, r.y_max));
  if ((xy - nearest).norm() >= best.distance) return;  // no point of the column is closer
  const Vec3 normal = Vec3(-c.b.x(), -c.b.y(), 1.0).normalized();
  const double height = point.z() - c.top(xy);
  if (c.area.contains(xy.x(), xy.y())) {
    const double along = normal.z() * height;  // signed distance to the face's plane
    const Vec3 foot = point - along * normal;
    if (along <= 0.0 || c.area.contains(foot.x(), foot.y())) {
      if (along < best.distance) {
        best.distance = along;
        best.direction = normal;
        best.closest = foot;
      }
      return;
    }
  } else if (height > 0.0) {
    const Vec3 foot = point - normal.z() * height * normal;
    if (c.area.contains(foot.x(), foot.y())) {
      offer(best, point, foot);
      return;
    }
  }
  const Eigen::Vector2d corners[4] = {
      {r.x_min, r.y_min}, {r.x_max, r.y_min}, {r.x_max, r.y_max}, {r.x_min, r.y_max}};
  for (int e = 0; e < 4; ++e) {
    const Eigen::Vector2d q = closest_on_edge(c, point, corners[e], corners[(e + 1) % 4]);
    offer(best, point, column_point(c, point, q));
  }
}

bool in_any_gap(const Terrain& terrain, double x, double y) {
  return std::any_of(terrain.gaps.begin(), terrain.gaps.end(),
                     [&](const TerrainGap& g) { return g.area.contains(x, y); });
}

// A point of the plane at the boundary of the gaps' union is on the ground's rim when the
// ground is there right beside it.
bool on_rim(const Terrain& terrain, const Eigen::Vector2d& xy) {
  constexpr double kProbe = 1e-9;
  for (double dx : {-kProbe, 0.0, kProbe})
    for (double dy : {-kProbe, 0.0, kProbe})
      if (!in_any_gap(terrain, xy.x() + dx, xy.y() + dy)) return true;
  return false;
}

// The ground slab: straight down where the ground is there. Over a gap the nearest ground is
// on the rim of the gaps' union, made of pieces of the gaps' sides: the nearest point of a
// piece is the projection onto its side, a gap's corner, or where two gaps' sides cross.
void offer_ground(TerrainDistance& best, const Terrain& terrain, const Vec3& point) {
  const double g = terrain.ground_height;
  if (!in_any_gap(terrain, point.x(), point.y())) {
    const double along = point.z() - g;
    if (along < best.distance) {
      best.distance = along;
      best.direction = Vec3::UnitZ();
      best.closest = Vec3(point.x(), point.y(), g);
    }
    return;
  }
  const auto candidate = [&](const Eigen::Vector2d& xy) {
    if (on_rim(terrain, xy)) offer(best, point, Vec3(xy.x(), xy.y(), std::min(point.z(), g)));
  };
  const double px = point.x(), py = point.y();
  for (const TerrainGap& gap : terrain.gaps) {
    const Rectangle& r = gap.area;
    const double cx = std::clamp(px, r.x_min, r.x_max), cy = std::clamp(py, r.y_min, r.y_max);
    for (const Eigen::Vector2d& xy : {Eigen::Vector2d(r.x_min, cy), Eigen::Vector2d(r.x_max, cy),
                                      Eigen::Vector2d(cx, r.y_min), Eigen::Vector2d(cx, r.y_max)})
      candidate(xy);
    for (double x : {r.x_min, r.x_max}) {
      for (const TerrainGap& other : terrain.gaps) {
        const Rectangle& o = other.area;
        for (double y : {r.y_min, r.y_max, o.y_min, o.y_max}) {
          // Corners of this gap, and its vertical sides crossing the other's horizontal ones.
          const bool on_this = y >= r.y_min && y <= r.y_max;
          const bool on_other = (y == o.y_min || y == o.y_max) && x >= o.x_min && x <= o.x_max;
          if (on_this && (y == r.y_min || y == r.y_max || on_other))
            candidate(Eigen::Vector2d(x, y));
        }
      }
    }
  }
}

}  // namespace

TerrainDistance terrain_distance(const Terrain& terrain, const Vec3& point) {
  TerrainDistance best;
  best.distance = kInf;
  if (terrain.has_ground) offer_ground(best, terrain, point);
  for (const TerrainBox& box : terrain.boxes)
    offer_column(best, Column{box.area, box.height, {0.0, 0.0}}, point);
  for (const TerrainIncline& incline : terrain.inclines) {
    // z = origin.z + tan(angle) ((x - ox) cos(heading) + (y - oy) sin(heading)).
    const Eigen::Vector2d b = std::tan(incline.angle) *
                              Eigen::Vector2d(std::cos(incline.heading), std::sin(incline.heading));
    offer_column(
        best, Column{incline.area, incline.origin.z() - b.dot(incline.origin.head<2>()), b}, point);
  }
  return best;
}

}  // namespace mato::motion
