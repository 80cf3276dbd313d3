#include "mato/check/impulse_checks.hpp"

#include <cmath>
#include <vector>

#include <Eigen/QR>

#include "mato/check/force_checks.hpp"
#include "mato/model/crba.hpp"
#include "mato/model/jacobian.hpp"
#include "mato/model/kinematics.hpp"

namespace mato::check {

TouchdownImpulse solve_touchdown_impulse(const CheckModel& cm, CheckData& data,
                                         const motion::Trajectory& trajectory, std::size_t k) {
  const motion::TrajectoryKnot& knot = trajectory.knots[k];
  const int nv = cm.model.nv;
  std::vector<int> legs;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (knot.contacts[static_cast<std::size_t>(leg)]) legs.push_back(leg);
  }
  const auto nc = static_cast<Eigen::Index>(legs.size());
  const VecX lhs = model::crba(cm.model, data.pin, knot.q) * (knot.v - data.knots[k].v_before);
  model::forward_kinematics(cm.model, data.pin, knot.q);
  MatX Jt = MatX::Zero(nv, 3 * nc);  // J_c^T
  MatX J(3, nv);
  for (Eigen::Index c = 0; c < nc; ++c) {
    J.setZero();
    model::frame_point_jacobian(cm.model, data.pin, cm.feet[static_cast<std::size_t>(legs[c])], J);
    Jt.middleCols(3 * c, 3) = J.transpose();
  }
  // Least squares: the impulse that best explains the velocity jump (rank-revealing QR, so a
  // singular leg still gives the minimum-residual answer).
  const VecX lambda = Jt.colPivHouseholderQr().solve(lhs);
  TouchdownImpulse out;
  out.knot = static_cast<int>(k);
  for (Eigen::Index c = 0; c < nc; ++c) out.impulses.col(legs[c]) = lambda.segment<3>(3 * c);
  out.residual = lhs - Jt * lambda;
  return out;
}

ImpulseResults check_impulses(const CheckModel& cm, CheckData& data,
                              const motion::Trajectory& trajectory) {
  ImpulseResults out;
  static constexpr std::array<const char*, 6> kRows = {"force x",  "force y",  "force z",
                                                       "moment x", "moment y", "moment z"};
  const double mu = cm.spec.options.friction;
  for (std::size_t k = 1; k < trajectory.size(); ++k) {
    if (!data.knots[k].touchdown) continue;
    const double dt = trajectory.knots[k].time - trajectory.knots[k - 1].time;
    const double scale = cm.weight * dt;  // N s
    const double t = trajectory.knots[k].time;
    const int ik = static_cast<int>(k);
    TouchdownImpulse impulse = solve_touchdown_impulse(cm, data, trajectory, k);
    for (Eigen::Index i = 0; i < impulse.residual.size(); ++i) {
      out.residual.consider(std::abs(impulse.residual[i]), cm.bounds.dynamics_fraction * scale, ik,
                            t,
                            i < 6 ? std::string_view(kRows[static_cast<std::size_t>(i)])
                                  : std::string_view(cm.joint_name(static_cast<int>(i) - 6)));
    }
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto l = static_cast<std::size_t>(leg);
      if (!trajectory.knots[k].contacts[l]) continue;
      const Vec3 lambda = impulse.impulses.col(leg);
      const Vec3& n = data.knots[k].surface[l].normal;
      out.cone.consider(cone_excess(lambda, n, mu), cm.bounds.cone_fraction * scale, ik, t,
                        motion::leg_name(leg));
      out.normal.consider(lambda.dot(n), -cm.bounds.normal_fraction * scale, ik, t,
                          motion::leg_name(leg));
    }
    out.impulses.push_back(std::move(impulse));
  }
  return out;
}

}  // namespace mato::check
