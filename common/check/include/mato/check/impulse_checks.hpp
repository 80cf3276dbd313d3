#pragma once
// Contract: the touchdown impulses, which a trajectory does not store. At a touchdown knot k
// (kinematics.hpp) the plastic impact of the feet in contact at k (landing and already down)
// must satisfy M(q_k) (v+ - v-) = J_c(q_k)^T Lambda, with v+ = v_k and v- from the positions.
// Lambda (3 per foot, world frame, N s) is solved by least squares; the residual rows are
// judged against dynamics_fraction * weight * dt (N s), and each foot's Lambda against the
// Coulomb cone (|Lambda_t| - mu Lambda_n <= cone_fraction * weight * dt) and
// Lambda_n >= -normal_fraction * weight * dt, the normal being the terrain's under the foot.
#include <vector>

#include "mato/check/kinematics.hpp"
#include "mato/check/report.hpp"

namespace mato::check {

struct TouchdownImpulse {
  int knot = 0;
  motion::LegVectors impulses = motion::LegVectors::Zero();  // N s, world; zero for swing feet
  VecX residual;                                             // nv, N s
};

struct ImpulseResults {
  CheckResult residual = make_result(CheckKind::ImpulseResidual, Sense::AtMost, "N s");
  CheckResult cone = make_result(CheckKind::ImpulseCone, Sense::AtMost, "N s");
  CheckResult normal = make_result(CheckKind::ImpulseNormal, Sense::AtLeast, "N s");
  std::vector<TouchdownImpulse> impulses;  // one per touchdown knot
};

// Least-squares impulses of touchdown knot k (needs compute_kinematics).
TouchdownImpulse solve_touchdown_impulse(const CheckModel& cm, CheckData& data,
                                         const motion::Trajectory& trajectory, std::size_t k);

ImpulseResults check_impulses(const CheckModel& cm, CheckData& data,
                              const motion::Trajectory& trajectory);

}  // namespace mato::check
