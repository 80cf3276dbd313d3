#pragma once
// What a planner returns and the MPC tracks: a time grid of whole-body and centroidal quantities.
#include <string>
#include <vector>

#include "mato/core/types.hpp"
#include "mato/motion/legs.hpp"

namespace mato::motion {

// q of the robot at the origin, level, joints zero (identity quaternion: w = 1).
inline ConfigVector neutral_configuration() {
  ConfigVector q = ConfigVector::Zero();
  q[6] = 1.0;
  return q;
}

// The state of the robot at one knot. Conventions of DESIGN.md: q = [p, quaternion x y z w,
// joints], v = [base linear velocity (world), base angular velocity (world), joint rates].
struct TrajectoryKnot {
  double time = 0.0;                          // s
  ConfigVector q = neutral_configuration();   // 19
  VelocityVector v = VelocityVector::Zero();  // 18
  JointVector tau = JointVector::Zero();      // 12, N m
  LegVectors forces = LegVectors::Zero();     // contact force on each foot, world frame, N
  Vec6 h = Vec6::Zero();    // centroidal momentum [linear k; angular l] (eq. 2), kg m/s, kg m^2/s
  Vec3 com = Vec3::Zero();  // CoM position, world frame, m
  LegVectors feet = LegVectors::Zero();  // foot frame origins of the robot model (the foot-sphere
                                         // centres of deploy/robots), world frame, m
  ContactSet contacts{};                 // stance flags

  Quat orientation() const { return Quat(q[6], q[3], q[4], q[5]); }  // Eigen takes w first
  Vec3 angular_momentum() const { return h.tail<3>(); }
  Vec3 linear_momentum() const { return h.head<3>(); }
  bool operator==(const TrajectoryKnot&) const = default;
};

struct Trajectory {
  std::string robot;                  // robot name, as in MotionSpec
  std::string motion;                 // motion name, as in MotionSpec
  std::vector<TrajectoryKnot> knots;  // strictly increasing times

  bool empty() const { return knots.empty(); }
  std::size_t size() const { return knots.size(); }
  double start_time() const;
  double end_time() const;
  double duration() const { return end_time() - start_time(); }
  bool operator==(const Trajectory&) const = default;
};

// Throws mato::Error naming the first bad knot: times not strictly increasing or not finite,
// non-finite entries, or a base quaternion whose norm is off 1 by more than `quaternion_tolerance`.
void check_trajectory(const Trajectory& trajectory, double quaternion_tolerance = 1e-6);

// The state at time t: exact at the knots; between two knots every quantity is linear in t except
// the base orientation, which is slerped and renormalized; contact flags are held from the knot at
// or before t. Times before the first / after the last knot clamp to that knot. The trajectory must
// not be empty and its times must be increasing.
TrajectoryKnot interpolate(const Trajectory& trajectory, double t);

// Index i of the interval [t_i, t_{i+1}) containing t (clamped to [0, size - 2]); 0 for one knot.
std::size_t segment_index(const Trajectory& trajectory, double t);

}  // namespace mato::motion
