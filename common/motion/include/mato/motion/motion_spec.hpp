#pragma once
// What the user asks the planner for (Sec. II of the paper): a robot, a contact schedule with its
// timings, the duration, initial / final / intermediate poses, the terrain, gravity, and options.
// Plain data; load it from YAML with load_motion_spec (motion_spec_yaml.hpp).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mato/core/types.hpp"
#include "mato/motion/contact_schedule.hpp"
#include "mato/motion/legs.hpp"
#include "mato/motion/terrain.hpp"

namespace mato::motion {

// A (partial) state target. Absent fields are left free to the planner. Orientation is kept as
// roll-pitch-yaw (rad, R = Rz(yaw) Ry(pitch) Rx(roll)) rather than a quaternion so that the
// winding survives: a 180 deg twist (yaw pi) is not the same request as yaw -pi.
struct Pose {
  std::optional<Vec3> position;          // base position, world frame, m
  std::optional<Vec3> rpy;               // base orientation, rad
  std::optional<Vec3> linear_velocity;   // base, world frame, m/s
  std::optional<Vec3> angular_velocity;  // base, world frame, rad/s
  std::optional<JointVector> joints;     // rad, leg order FR FL HR HL, abad hip knee
  // Footholds: each foot's contact point with the terrain (not the foot-sphere centre, which sits
  // foot_radius along the terrain normal above it), world frame, m (column = leg).
  std::optional<LegVectors> feet;
  bool operator==(const Pose&) const = default;
};

// An intermediate pose imposed at a knot (e.g. each landing of the parkour).
struct Waypoint {
  double time = 0.0;  // s, on the knot grid, inside (0, duration)
  Pose pose;
  bool operator==(const Waypoint&) const = default;
};

// Weights of the whole-body optimisation's pull towards CEN (Psi_wbd of Formulation 2, and the
// L_wbd posture term towards CEN's trunk orientation) that a motion needs other than the
// planner's: a term left empty keeps the planner's weight. Why a motion would: the
// contact motions reach consensus by tracking CEN's feet closely, while the zero-g reorientation
// must leave the WBD free to move its legs off CEN's feet in its first iteration, or it does not
// turn (MotionOptions::first_iteration_tracking, docs/consensus.md).
enum class TrackingTerm {
  Com,
  LinearMomentum,
  AngularMomentum,
  FeetSwing,
  FeetStance,
  BaseOrientation
};
inline constexpr int kNumTrackingTerms = 6;
static_assert(static_cast<int>(TrackingTerm::BaseOrientation) + 1 == kNumTrackingTerms);
// YAML and message names: com, linear_momentum, angular_momentum, feet_swing, feet_stance,
// base_orientation.
const char* tracking_term_name(TrackingTerm term);

struct WholeBodyTracking {
  std::array<std::optional<double>, kNumTrackingTerms> weights{};  // by TrackingTerm, each >= 0
  const std::optional<double>& operator[](TrackingTerm t) const {
    return weights[static_cast<int>(t)];
  }
  std::optional<double>& operator[](TrackingTerm t) { return weights[static_cast<int>(t)]; }
  bool operator==(const WholeBodyTracking&) const = default;
  // These weights with every term `overrides` sets replaced by its weight.
  WholeBodyTracking overridden_by(const WholeBodyTracking& overrides) const;
};

struct MotionOptions {
  bool ellipsoid = false;        // equimomental-ellipsoid inertia variables in CEN (Sec. III-C)
  double time_step = 0.01;       // s, knot spacing (the paper's universal 0.01 s, Sec. V-A)
  double friction = 0.6;         // Coulomb coefficient of the friction pyramid (3h)
  int consensus_iterations = 3;  // alternating CEN-WBD iterations (the paper runs 3)
  // Limits of the centroidal optimisation when the motion needs others than the planner's
  // defaults (mato::centroidal::ConstraintSettings): the parkour's long hops need a larger
  // kinematic box and more force per foot than a jump in place.
  std::optional<Vec3> kinematic_box;       // half extents of each foot's range box, base frame, m
  std::optional<double> max_normal_force;  // per foot, as a multiple of the robot's weight
  // The whole-body plan's bound on how fast a stance force changes, N/s per foot and world axis
  // (WholeBodyProblemSettings::force_rate; 0: none), in place of the planner's.
  std::optional<double> force_rate;
  // Mid-swing clearance of the feet above the terrain in the whole-body plan, m
  // (WholeBodyProblemSettings::swing_clearance), in place of the planner's.
  std::optional<double> swing_clearance;
  WholeBodyTracking wholebody_tracking;
  // Replaces terms of wholebody_tracking in the first alternating iteration only (and so in a
  // hierarchical plan), whose CEN has no whole-body feedback yet: there CEN's swing feet say
  // nothing of how the legs must move, and a motion may track them more loosely than once they
  // are the WBD's own (the zero-g reorientation, docs/consensus.md).
  WholeBodyTracking first_iteration_tracking;
  // The weights of alternating iteration `iteration` (1-based).
  WholeBodyTracking tracking_in_iteration(int iteration) const;
  bool operator==(const MotionOptions&) const = default;
};

struct MotionSpec {
  std::string name;         // e.g. "twisting_jump"
  std::string description;  // free text
  std::string robot;        // e.g. "mini_cheetah"; <robots_dir>/<robot>.yaml
  double duration = 0.0;    // s, T
  ContactSchedule contacts;
  Pose initial;  // position and rpy always present; velocities default to zero
  Pose final;
  std::vector<Waypoint> waypoints;  // sorted by time
  Terrain terrain;
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);  // m/s^2
  MotionOptions options;

  // Knots t_k = k * time_step, k = 0 .. knot_count() - 1 (both ends included).
  int knot_count() const;
  double knot_time(int k) const { return k * options.time_step; }
  ContactSet contacts_at_knot(int k) const {
    return contacts.contacts_at_knot(k, options.time_step);
  }

  bool operator==(const MotionSpec&) const = default;
};

// R = Rz(yaw) Ry(pitch) Rx(roll).
Quat quaternion_from_rpy(const Vec3& rpy);

}  // namespace mato::motion
