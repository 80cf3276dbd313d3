#pragma once
// Contract: the per-trajectory workspace (Pinocchio's Data role) and the kinematics every check
// reads, computed once by compute_kinematics from q and v with the model library's forward
// kinematics and frame velocities (not from the trajectory's stored feet / com / h, which are
// the planner's own claims).
//
// Touchdowns: the planner stores the post-impact velocity v+ at a touchdown knot k (the first
// knot where a leg is in contact that was not at k - 1) and steps q_k = q_{k-1} (+) dt v-, so
// the pre-impact velocity is recovered from the positions: v- = (q_k (-) q_{k-1}) / dt. After a
// flight interval only its joint rows are: a step that conserves momentum does not move the base
// by v-, and the base velocity of v- is the one the conserved momentum dictates at q_k
// (flight_base_velocity), the physics of the interval rather than any planner's step.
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

// The base velocity at configuration q with joint rates v.tail(12) whose centroidal momentum is
// the flight's: A(q) [v_b; v_j] = A(from.q) from.v + dt [m g; 0].
Vec6 flight_base_velocity(const CheckModel& cm, CheckData& data, const motion::TrajectoryKnot& from,
                          const VecX& q, const VecX& v, double dt);

// Fills data.knots. Throws mato::Error if the trajectory has fewer than 2 knots, times that do
// not increase, or a knot that is not finite.
void compute_kinematics(const CheckModel& cm, CheckData& data,
                        const motion::Trajectory& trajectory);

}  // namespace mato::check
