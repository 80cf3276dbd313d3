#pragma once
// Per-leg vocabulary shared by every motion type: leg order, contact sets, and the fixed-size
// vectors of a 12-joint quadruped (q has 19 entries, v 18, tau 12; see DESIGN.md conventions).
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "mato/core/types.hpp"

namespace mato::motion {

// Leg indices in the design's order. Hind legs are HR/HL (Unitree calls them RR/RL).
enum class Leg : int { FR = 0, FL = 1, HR = 2, HL = 3 };
inline constexpr std::array<std::string_view, kNumLegs> kLegNames = {"FR", "FL", "HR", "HL"};

inline constexpr int index(Leg leg) { return static_cast<int>(leg); }
inline constexpr std::string_view leg_name(int leg) {
  return kLegNames.at(static_cast<std::size_t>(leg));
}
// The index of "FR", "FL", "HR" or "HL"; nullopt for anything else.
std::optional<int> leg_index(std::string_view name);

inline constexpr int kConfigSize = 7 + kNumJoints;  // p (3), quaternion x y z w (4), joints
inline constexpr int kVelocitySize =
    6 + kNumJoints;  // v_base (3), omega (3), world frame; joint rates

using ConfigVector = Eigen::Matrix<double, kConfigSize, 1>;
using VelocityVector = Eigen::Matrix<double, kVelocitySize, 1>;
using JointVector = Eigen::Matrix<double, kNumJoints, 1>;
// One 3-vector per leg, column j = leg j (foot positions, contact forces).
using LegVectors = Eigen::Matrix<double, 3, kNumLegs>;

// Which legs are in stance; element j = leg j.
using ContactSet = std::array<bool, kNumLegs>;

inline int count(const ContactSet& contacts) {
  int n = 0;
  for (bool c : contacts) n += c ? 1 : 0;
  return n;
}
// "FR+HL", or "flight" when no leg is in stance.
std::string to_string(const ContactSet& contacts);

}  // namespace mato::motion
