#pragma once
// What the knot's constraint terms (internal) have in common: the rows' units, reading the knot's
// shared data, a workspace with a point-Jacobian scratch, and the terrain and friction geometry.
#include <array>
#include <cmath>

#include "contact_geometry.hpp"
#include "mato/core/error.hpp"
#include "mato/motion/terrain.hpp"
#include "mato/motion/terrain_distance.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/knot_shared.hpp"

namespace mato::wholebody::detail {

// One unit of a row is a physically large violation (knot_constraints.hpp).
constexpr double kDistanceUnit = 0.1;  // m: a row value of 0.01 is 1 mm
constexpr double kAngleUnit = 1.0;     // rad
constexpr double kSpeedUnit = 1.0;     // m/s: a row value of 0.01 is 1 cm/s

inline const KnotShared& knot_shared(const ocp::ResidualData& data, const char* what) {
  ensure(data.shared != nullptr, "{}: evaluated without the knot's shared data", what);
  return static_cast<const KnotShared&>(*data.shared);
}

// The knot's shared data of a term that reads the contact forces (or impulses) of `contacts`
// legs: one error naming the term when they are missing or of another count.
inline const KnotShared& knot_forces(const ocp::ResidualData& data, const char* what,
                                     int contacts) {
  const KnotShared& s = knot_shared(data, what);
  ensure(s.lambda && s.lambda->size() == 3 * contacts, "{}: {} force entries for {} contacts", what,
         s.lambda ? s.lambda->size() : 0, contacts);
  return s;
}

// The same for the derivatives: the forces' Jacobians must be there (d/du only if `uses_u`).
inline const KnotShared& knot_force_derivatives(const ocp::ResidualData& data, const char* what,
                                                int contacts, bool uses_u) {
  const KnotShared& s = knot_forces(data, what, contacts);
  ensure(s.lambda_x && (!uses_u || s.lambda_u), "{}: derivatives without the forces' derivatives",
         what);
  return s;
}

// The Jacobians of row i = w . f of a term linear in one contact force f, the 3 entries of the
// knot's lambda from `block` x 3, through the force's derivatives d lambda / d(x, u).
inline void force_row_jacobian(ocp::ResidualData& data, int i, const Vec3& w, const KnotShared& s,
                               int block, bool uses_u) {
  data.Rx.row(i).noalias() = w.transpose() * s.lambda_x->middleRows(3 * block, 3);
  if (uses_u) data.Ru.row(i).noalias() = w.transpose() * s.lambda_u->middleRows(3 * block, 3);
}

// A term's workspace with room for one foot's 3 x nv point Jacobian.
struct PointJacobianData final : ocp::ResidualData {
  PointJacobianData(const ocp::Residual& residual, ocp::SharedData* shared_data, int nv)
      : ocp::ResidualData(residual, shared_data), J(MatX::Zero(3, nv)) {}
  MatX J;
};

inline MatX& point_jacobian_scratch(ocp::ResidualData& data) {
  return static_cast<PointJacobianData&>(data).J;
}

// The five rows a . f <= 0 of the pyramid inscribed in the cone |f_t| <= mu f_n.
inline std::array<Vec3, 5> inscribed_pyramid(const Vec3& n, double mu) {
  Vec3 t1, t2;
  tangents(n, t1, t2);
  const double m = mu / std::sqrt(2.0);
  return {-n, t1 - m * n, -t1 - m * n, t2 - m * n, -t2 - m * n};
}

// Signed distance of a sphere of `radius` at p to the terrain's solids (faces, and the edges
// of gaps, boxes and ramps), and its gradient. +inf where there is no terrain at all.
inline double sphere_distance(const motion::Terrain& terrain, const Vec3& p, double radius,
                              Vec3& grad) {
  const motion::TerrainDistance solid = motion::terrain_distance(terrain, p);
  grad = solid.direction;
  return solid.distance - radius;
}

}  // namespace mato::wholebody::detail
