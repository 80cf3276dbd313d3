#pragma once
// Geometry shared by the knot costs and constraints (internal): a foot frame's world position
// and the tangent basis of a terrain normal for friction pyramids.
#include <cmath>

#include "mato/model/data.hpp"
#include "mato/model/model.hpp"

namespace mato::wholebody::detail {

// Unit tangents t1, t2 with (t1, t2, n) right-handed, around the unit normal n.
inline void tangents(const Vec3& n, Vec3& t1, Vec3& t2) {
  const Vec3 seed = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  t1 = (seed - seed.dot(n) * n).normalized();
  t2 = n.cross(t1);
}

// The foot frame's origin in the world, from the body placements in `data`.
inline Vec3 foot_position(const model::Model& m, const model::Data& data, model::FrameIndex f) {
  const model::Frame& frame = m.frames[static_cast<std::size_t>(f)];
  return data.oMi[static_cast<std::size_t>(frame.body)].act(frame.placement.translation);
}

}  // namespace mato::wholebody::detail
