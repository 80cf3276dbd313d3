#pragma once
// Which feet carry load, from the joint torques: with a light leg in quasi-static balance the
// ground force on a foot is f = -J^-T tau (base frame), the Jacobian of that leg. A foot is in
// contact once the world-vertical component of f rises above force_on and until it falls below
// force_off (hysteresis); between the two thresholds the trust ramps linearly from 0 to 1, and
// the filter weights that foot's measurements with it. The gateway has no contact schedule;
// leg inertia during fast swings can read as force, which the trust ramp softens.
#include <array>

#include "mato/core/types.hpp"
#include "mato/core/yaml.hpp"
#include "mato/estimation/leg_kinematics.hpp"

namespace mato::estimation {

struct ContactConfig {
  // Chosen: a 9 kg robot puts about 22 N on each of four feet and 44 N on each of two.
  double force_on = 12.0;  // N
  double force_off = 5.0;  // N
};
ContactConfig parse_contact_config(const YamlNode& node, const ContactConfig& defaults);

class ContactEstimator {
 public:
  explicit ContactEstimator(ContactConfig config);

  // kinematics already updated at the current q; world_from_base is the base orientation.
  void update(const LegKinematics& kinematics, const Mat3& world_from_base, const JointVector& tau);

  bool contact(int leg) const { return contact_.at(static_cast<std::size_t>(leg)); }
  double trust(int leg) const { return trust_.at(static_cast<std::size_t>(leg)); }
  // Ground force on the foot, world frame.
  const Vec3& force(int leg) const { return force_.at(static_cast<std::size_t>(leg)); }
  void reset();

 private:
  ContactConfig config_;
  std::array<bool, kNumLegs> contact_{};
  std::array<double, kNumLegs> trust_{};
  std::array<Vec3, kNumLegs> force_{};
};

}  // namespace mato::estimation
