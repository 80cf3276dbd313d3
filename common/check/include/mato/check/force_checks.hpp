#pragma once
// Contract: the stored contact forces of the knots that start an interval (0 .. n-2; the last
// knot's forces are a copy of the one before). For a stance foot with terrain normal n (under
// the foot-sphere centre; +z where unsupported): f_n = f . n, f_t = f - f_n n, and
//   |f_t| - mu f_n <= cone_fraction * weight     (FrictionCone, N)
//   f_n >= -normal_fraction * weight             (NormalForce, N)
// A swing foot must carry no force: |f| <= liftoff_fraction * weight (LiftoffForce, N).
#include "mato/check/kinematics.hpp"
#include "mato/check/report.hpp"

namespace mato::check {

struct ForceResults {
  CheckResult cone = make_result(CheckKind::FrictionCone, Sense::AtMost, "N");
  CheckResult normal = make_result(CheckKind::NormalForce, Sense::AtLeast, "N");
  CheckResult liftoff = make_result(CheckKind::LiftoffForce, Sense::AtMost, "N");
};

// The cone excess |f_t| - mu f_n of force f against unit normal n.
double cone_excess(const Vec3& f, const Vec3& n, double mu);

ForceResults check_forces(const CheckModel& cm, const CheckData& data,
                          const motion::Trajectory& trajectory);

}  // namespace mato::check
