#include "mato/estimation/contact_estimator.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace mato::estimation {

ContactConfig parse_contact_config(const YamlNode& node, const ContactConfig& defaults) {
  node.expect_only_keys({"force_on", "force_off"});
  ContactConfig c = defaults;
  c.force_on = node.get_or("force_on", c.force_on);
  c.force_off = node.get_or("force_off", c.force_off);
  if (!(c.force_off >= 0.0 && c.force_on > c.force_off))
    node.fail_here("need 0 <= force_off < force_on, got force_off {} and force_on {}", c.force_off,
                   c.force_on);
  return c;
}

ContactEstimator::ContactEstimator(ContactConfig config) : config_(config) {
  ensure(config_.force_off >= 0.0 && config_.force_on > config_.force_off,
         "contact: need 0 <= force_off < force_on, got {} and {}", config_.force_off,
         config_.force_on);
  reset();
}

void ContactEstimator::reset() {
  contact_.fill(false);
  trust_.fill(0.0);
  force_.fill(Vec3::Zero());
}

void ContactEstimator::update(const LegKinematics& kinematics, const Mat3& world_from_base,
                              const JointVector& tau) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<std::size_t>(leg);
    const Eigen::PartialPivLU<Mat3> jt(kinematics.jacobian(leg).transpose());
    // A straight leg is singular: no force estimate, no contact from this leg this cycle.
    const double conditioning = std::abs(jt.determinant());
    Vec3 f = Vec3::Zero();
    if (conditioning > 1e-9) f = -(world_from_base * jt.solve(tau.segment<3>(kJointsPerLeg * leg)));
    if (!f.allFinite()) f.setZero();
    force_[l] = f;
    const double fz = f.z();
    if (fz > config_.force_on) contact_[l] = true;
    if (fz < config_.force_off) contact_[l] = false;
    trust_[l] =
        std::clamp((fz - config_.force_off) / (config_.force_on - config_.force_off), 0.0, 1.0);
  }
}

}  // namespace mato::estimation
