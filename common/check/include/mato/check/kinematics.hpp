#pragma once
// Contract: the per-trajectory workspace (Pinocchio's Data role) and the kinematics every check
// reads, computed once by compute_kinematics from q and v with the model library's forward
// kinematics and frame velocities (not from the trajectory's stored feet / com / h, which are
// the planner's own claims).
//
// Touchdowns: the planner stores the post-impact velocity v+ at a touchdown knot k (the first
// knot where a leg is in contact that was not at k - 1) and steps q_k = q_{k-1} (+) dt v-, so
// the pre-impact velocity is recovered from the positions: v- = (q_k (-) q_{k-1}) / dt.
#include <array>
#include <vector>

#include "mato/check/check_model.hpp"
#include "mato/check/terrain_distance.hpp"
#include "mato/model/data.hpp"
#include "mato/motion/trajectory.hpp"

namespace mato::check {

struct KnotKinematics {
  motion::LegVectors feet = motion::LegVectors::Zero();           // sphere centres, world, m
  motion::LegVectors foot_velocity = motion::LegVectors::Zero();  // of the centres, world, m/s
  std::array<SurfaceDistance, kNumLegs> surface{};                // per foot
  bool touchdown = false;  // some leg lands at this knot (k > 0)
  VecX v_before;           // touchdown knots: v- (nv), else empty
};

struct CheckData {
  explicit CheckData(const CheckModel& cm);
  model::Data pin;
  std::vector<KnotKinematics> knots;
  VecX scratch_v;  // nv
};

// The leg lands at knot k: in contact at k, not at k - 1 (k > 0).
bool lands(const motion::Trajectory& trajectory, std::size_t k, int leg);

// Fills data.knots. Throws mato::Error if the trajectory has fewer than 2 knots, times that do
// not increase, or a knot that is not finite.
void compute_kinematics(const CheckModel& cm, CheckData& data, const motion::Trajectory& trajectory);

}  // namespace mato::check
