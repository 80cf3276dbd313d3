#pragma once
// Contract: the stored contact forces of the knots that start an interval (0 .. n-2; the last
// knot's forces are a copy of the one before). For a stance foot with terrain normal n (under
// the foot-sphere centre; +z where unsupported): f_n = f . n, f_t = f - f_n n, and
//   |f_t| - mu f_n <= cone_fraction * weight     (FrictionCone, N)
//   f_n >= -normal_fraction * weight             (NormalForce, N)
// A swing foot must carry no force: |f| <= liftoff_fraction * weight (LiftoffForce, N).
// Where the spec sets options.force_rate r > 0, a stance force changes by at most r dt per world
// axis from one knot to the next within a stance, and from its last stance knot to zero at a
// lift-off: max_i |f_k - f_(k-1)|_i <= r dt + force_step_fraction * weight (ForceStep, N). Not
// across a knot where any leg lands (an impact starts the forces afresh), and not from a
// touchdown. Without a rate the step is not judged; its worst is named in the note.
#include "mato/check/kinematics.hpp"
#include "mato/check/report.hpp"

namespace mato::check {

struct ForceResults {
  CheckResult cone = make_result(CheckKind::FrictionCone, Sense::AtMost, "N");
  CheckResult normal = make_result(CheckKind::NormalForce, Sense::AtLeast, "N");
  CheckResult liftoff = make_result(CheckKind::LiftoffForce, Sense::AtMost, "N");
  CheckResult step = make_result(CheckKind::ForceStep, Sense::AtMost, "N");
};

// The cone excess |f_t| - mu f_n of force f against unit normal n.
double cone_excess(const Vec3& f, const Vec3& n, double mu);

ForceResults check_forces(const CheckModel& cm, const CheckData& data,
                          const motion::Trajectory& trajectory);
// The ForceStep rows alone, into `out`.
void check_force_steps(const CheckModel& cm, const motion::Trajectory& trajectory,
                       CheckResult& out);

}  // namespace mato::check
