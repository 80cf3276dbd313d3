#include "diagnosis.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include <spdlog/fmt/fmt.h>

namespace mato::centroidal::detail {

std::string likely_cause(ConstraintKind kind, const CentroidalOptions& options) {
  const Vec3& box = options.constraints.box_half_extent;
  switch (kind) {
    case ConstraintKind::KinematicRange:
      return fmt::format(
          "the legs cannot reach: the motion asks for a step, jump or pose that puts a foot outside its "
          "kinematic box (+-{:.2f}, +-{:.2f}, +-{:.2f} m about the nominal foothold), e.g. a jump longer than "
          "the legs allow or footholds that contradict the body pose",
          box.x(), box.y(), box.z());
    case ConstraintKind::NormalForce:
    case ConstraintKind::FrictionPyramid:
    case ConstraintKind::ComPositionIntegration:
    case ConstraintKind::ComVelocityIntegration:
      return fmt::format(
          "the contact forces cannot produce the CoM motion the targets ask for within the friction pyramid "
          "and the normal-force limit ({:.1f} x body weight per foot), e.g. a jump longer or higher than the "
          "legs allow in the stance time given",
          options.constraints.max_normal_force_factor);
    case ConstraintKind::ThetaIntegration:
    case ConstraintKind::AngularMomentumIntegration:
    case ConstraintKind::AngularMomentumRate:
    case ConstraintKind::AngularMomentumInertia:
      return "the orientation targets need an angular momentum the contact forces cannot produce (without "
             "contacts, or with a constant inertia, the trunk cannot turn: a rigid body keeps its angular "
             "momentum)";
    case ConstraintKind::EllipsoidMass:
      return "the equimomental ellipsoid cannot keep the robot's mass";
    case ConstraintKind::NoSlip:
    case ConstraintKind::TerrainHeight:
      return "a stance foot cannot stay on the terrain where the contact schedule puts it";
    case ConstraintKind::PositionTarget:
    case ConstraintKind::AngularVelocityTarget: return "a base target of the spec is out of reach";
  }
  return "unknown";
}

std::string explain_failure(const CentroidalNlp& nlp, const double* x, const std::string& what,
                            const CentroidalOptions& options) {
  const VecX violation = nlp.row_violations(x);
  if (violation.size() > 0 && !std::isfinite(violation.maxCoeff())) {
    // Some rows cannot be evaluated: a stance foot over a point without support.
    for (int row = 0; row < nlp.num_constraints(); ++row) {
      const ConstraintInfo& info = nlp.constraint_info(row);
      if (info.kind != ConstraintKind::TerrainHeight) continue;
      const int p = nlp.indices(info.knot).p[static_cast<std::size_t>(info.leg)];
      if (!nlp.problem().spec.terrain.supported(x[p], x[p + 1]))
        return fmt::format(
            "{}; likely cause: stance foot {} is over unsupported terrain (a gap?) at ({:.3f}, {:.3f}) "
            "m, knot {}",
            what, motion::leg_name(info.leg), x[p], x[p + 1], info.knot);
    }
    return what + "; the constraints cannot be evaluated at the final point";
  }
  std::vector<int> rows(static_cast<std::size_t>(violation.size()));
  std::iota(rows.begin(), rows.end(), 0);
  std::sort(rows.begin(), rows.end(), [&](int a, int b) { return violation[a] > violation[b]; });
  constexpr double kViolated = 1e-6;
  if (rows.empty() || violation[rows.front()] <= kViolated)
    return fmt::format(
        "{}; the constraints hold (violation {:.2g}) but the optimum was not reached: raise the "
        "iteration or time limit, or warm-start",
        what, rows.empty() ? 0.0 : violation[rows.front()]);
  std::string worst;
  std::set<ConstraintKind> kinds;
  for (int row : rows) {
    if (violation[row] <= kViolated || kinds.size() == 3) break;
    const ConstraintKind kind = nlp.constraint_info(row).kind;
    if (!kinds.insert(kind).second) continue;
    worst += fmt::format("{}{} (by {:.3g})", worst.empty() ? "" : "; ",
                         nlp.describe_constraint(row), violation[row]);
  }
  return fmt::format("{}; likely cause: {}. Largest violations: {}", what,
                     likely_cause(nlp.constraint_info(rows.front()).kind, options), worst);
}

}  // namespace mato::centroidal::detail
