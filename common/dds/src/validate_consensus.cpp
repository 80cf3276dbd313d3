// CentroidalReference, WholeBodyReference, WorkerStatus. The PlanRequest inside a
// CentroidalReference is checked by the conversion (convert_consensus.cpp), which names it.
#include "validator.hpp"

namespace mato::dds {

using detail::Validator;

namespace {

void check_stats(Validator& v, const mato_msg_SolveStats& stats) {
  auto scope = v.field("stats");
  v.non_negative("solve_time_s", stats.solve_time_s);
  v.finite("cost", stats.cost);
  v.non_negative("constraint_violation", stats.constraint_violation);
  v.terminated("message", stats.message);
}

// Ranges of a consensus reference, far outside any plan of a legged robot and far inside what
// breaks a solver: a reference that passes them is a plan, one that fails them is an error or
// an attack (a 1e300 m foothold would reach Ipopt or FDDP as a number).
constexpr double kMaxPosition = 1e4;         // m (the robot's state bounds: 10 km from the origin)
constexpr double kMaxLinearMomentum = 1e4;   // kg m/s (100 kg at 100 m/s)
constexpr double kMaxAngularMomentum = 1e4;  // kg m^2/s
constexpr double kMaxForce = 1e5;            // N per foot
constexpr double kMaxInertia = 1e4;          // kg m^2 per entry
constexpr double kMaxSpeed = 1e2;            // m/s of the base
constexpr double kMaxTurnRate = 1e3;         // rad/s of the base or a joint
constexpr double kMaxJointAngle = 1e2;       // rad (unwrapped joints stay within a few turns)
constexpr double kMaxTorque = 1e4;           // N m

void check_centroidal_ranges(Validator& v, const mato_msg_Vec3& com,
                             const mato_msg_Vec3& linear_momentum,
                             const mato_msg_Vec3& angular_momentum,
                             const mato_msg_Vec3 (&feet)[mato_msg_NUM_LEGS],
                             const mato_msg_Vec3 (&forces)[mato_msg_NUM_LEGS],
                             const mato_msg_Mat3& inertia, std::string_view inertia_name) {
  v.bounded("com", com, kMaxPosition);
  v.bounded("linear_momentum", linear_momentum, kMaxLinearMomentum);
  v.bounded("angular_momentum", angular_momentum, kMaxAngularMomentum);
  detail::check_vec3s(v, "foot_position", feet, kMaxPosition);
  detail::check_vec3s(v, "contact_force", forces, kMaxForce);
  detail::check_symmetric(v, inertia_name, inertia);
  v.bounded(inertia_name, inertia, kMaxInertia);
}

template <typename Msg> void check_reference_header(Validator& v, const Msg& msg) {
  detail::check_header(v, msg.header);
  if (v.ok() && msg.iteration == 0) v.fail("iteration", "is 0; iterations count from 1");
  check_stats(v, msg.stats);
  v.at_most("knots", msg.knots, mato_msg_MAX_KNOTS);
  detail::check_knot_times(v, msg.knots);
  v.terminated("worker", msg.worker);
}

}  // namespace

std::optional<std::string> validate(const mato_msg_CentroidalReference& msg) {
  Validator v("CentroidalReference");
  check_reference_header(v, msg);
  v.terminated("planner", msg.planner);
  if (v.ok() && msg.knots._length == 0) v.fail("knots", "is empty");
  for (std::uint32_t i = 0; i < msg.knots._length && v.ok(); ++i) {
    auto scope = v.element("knots", i);
    const mato_msg_CentroidalKnot& k = msg.knots._buffer[i];
    check_centroidal_ranges(v, k.com, k.linear_momentum, k.angular_momentum, k.foot_position,
                            k.contact_force, k.ellipsoid_inertia, "ellipsoid_inertia");
    v.finite("orientation", k.orientation);  // unit norm: checked by the conversion
  }
  return std::move(v).result();
}

std::optional<std::string> validate(const mato_msg_WholeBodyReference& msg) {
  Validator v("WholeBodyReference");
  check_reference_header(v, msg);
  if (v.ok() && msg.usable && msg.knots._length == 0)
    v.fail("knots", "is empty although usable is true");
  if (v.ok() && msg.usable && msg.declined) v.fail("declined", "is true although usable is true");
  v.terminated("reason", msg.reason);
  for (std::uint32_t i = 0; i < msg.knots._length && v.ok(); ++i) {
    auto scope = v.element("knots", i);
    const mato_msg_WholeBodyKnot& k = msg.knots._buffer[i];
    check_centroidal_ranges(v, k.com, k.linear_momentum, k.angular_momentum, k.foot_position,
                            k.contact_force, k.crb_inertia, "crb_inertia");
    detail::check_base(v, k.base);
    if (v.ok()) {
      auto base = v.field("base");
      v.bounded("position", k.base.position, kMaxPosition);
      v.bounded("linear_velocity", k.base.linear_velocity, kMaxSpeed);
      v.bounded("angular_velocity", k.base.angular_velocity, kMaxTurnRate);
    }
    detail::check_joints(v, k.joints);
    if (v.ok()) {
      auto joints = v.field("joints");
      v.bounded("position", k.joints.position, kMaxJointAngle);
      v.bounded("velocity", k.joints.velocity, kMaxTurnRate);
      v.bounded("effort", k.joints.effort, kMaxTorque);
    }
    detail::check_vec3s(v, "foothold", k.foothold, kMaxPosition);
  }
  return std::move(v).result();
}

std::optional<std::string> validate(const mato_msg_WorkerStatus& msg) {
  Validator v("WorkerStatus");
  detail::check_header(v, msg.header);
  v.non_empty("worker", msg.worker);
  v.enumerator("state", msg.state, mato_msg_WORKER_STOPPING);
  v.positive("heartbeat_period_s", msg.heartbeat_period_s);
  if (v.ok() && msg.heartbeat_period_s > kMaxHeartbeatPeriod)
    v.fail("heartbeat_period_s", "= {} is outside (0, {}] s", msg.heartbeat_period_s,
           kMaxHeartbeatPeriod);
  v.count_in("iteration", msg.iteration, 0, kMaxConsensusIterations);
  return std::move(v).result();
}

}  // namespace mato::dds
