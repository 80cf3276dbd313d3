// PlanRequest, PlanStatus, PlanCancel.
#include <numbers>
#include <set>
#include <string_view>

#include "mato/motion/motion_spec.hpp"
#include "validator.hpp"

namespace mato::dds {

using detail::Validator;

namespace {

void check_pose_target(Validator& v, std::string_view name, const mato_msg_PoseTarget& pose) {
  auto scope = v.field(name);
  if (pose.has_position) v.finite("position", pose.position);
  if (pose.has_rpy) v.finite("rpy", pose.rpy);
  if (pose.has_linear_velocity) v.finite("linear_velocity", pose.linear_velocity);
  if (pose.has_angular_velocity) v.finite("angular_velocity", pose.angular_velocity);
  if (pose.has_joints) v.finite("joints", pose.joints);
  if (pose.has_feet) detail::check_vec3s(v, "feet", pose.feet);
}

void check_rectangle(Validator& v, const mato_msg_Rectangle& r) {
  auto scope = v.field("area");
  v.finite("x_min", r.x_min);
  v.finite("x_max", r.x_max);
  v.finite("y_min", r.y_min);
  v.finite("y_max", r.y_max);
  if (v.ok() && r.x_min > r.x_max) v.fail("x_min", "= {} is above x_max = {}", r.x_min, r.x_max);
  if (v.ok() && r.y_min > r.y_max) v.fail("y_min", "= {} is above y_max = {}", r.y_min, r.y_max);
}

void check_terrain(Validator& v, const mato_msg_TerrainSpec& terrain) {
  auto scope = v.field("terrain");
  v.finite("ground_height", terrain.ground_height);
  v.at_most("boxes", terrain.boxes, mato_msg_MAX_TERRAIN_PARTS);
  v.at_most("inclines", terrain.inclines, mato_msg_MAX_TERRAIN_PARTS);
  v.at_most("gaps", terrain.gaps, mato_msg_MAX_TERRAIN_PARTS);
  for (std::uint32_t i = 0; i < terrain.boxes._length && v.ok(); ++i) {
    auto element = v.element("boxes", i);
    check_rectangle(v, terrain.boxes._buffer[i].area);
    v.finite("height", terrain.boxes._buffer[i].height);
  }
  for (std::uint32_t i = 0; i < terrain.inclines._length && v.ok(); ++i) {
    auto element = v.element("inclines", i);
    const mato_msg_TerrainIncline& incline = terrain.inclines._buffer[i];
    check_rectangle(v, incline.area);
    v.finite("origin", incline.origin);
    v.finite("heading", incline.heading);
    v.finite("angle", incline.angle);
    if (v.ok() && !(std::abs(incline.angle) < std::numbers::pi / 2))
      v.fail("angle", "= {} rad is not inside (-pi/2, pi/2)", incline.angle);
  }
  for (std::uint32_t i = 0; i < terrain.gaps._length && v.ok(); ++i) {
    auto element = v.element("gaps", i);
    check_rectangle(v, terrain.gaps._buffer[i].area);
  }
}

void check_schedule(Validator& v, const mato_msg_LegSchedule (&legs)[mato_msg_NUM_LEGS],
                    std::int64_t duration) {
  constexpr std::string_view kLegs[] = {"FR", "FL", "HR", "HL"};
  for (std::size_t leg = 0; leg < mato_msg_NUM_LEGS && v.ok(); ++leg) {
    auto leg_scope = v.element("contacts", leg);
    const auto& stance = legs[leg].stance;
    v.at_most("stance", stance, mato_msg_MAX_CONTACT_PHASES);
    for (std::uint32_t i = 0; i < stance._length && v.ok(); ++i) {
      auto scope = v.element("stance", i);
      const mato_msg_StanceInterval& s = stance._buffer[i];
      if (s.start_ns < 0) v.fail("start_ns", "= {} is negative ({} leg)", s.start_ns, kLegs[leg]);
      else if (s.end_ns <= s.start_ns)
        v.fail("end_ns", "= {} is not after start_ns = {} ({} leg)", s.end_ns, s.start_ns,
               kLegs[leg]);
      else if (s.end_ns > duration)
        v.fail("end_ns", "= {} is after the duration {} ns ({} leg)", s.end_ns, duration,
               kLegs[leg]);
      else if (i > 0 && s.start_ns <= stance._buffer[i - 1].end_ns)
        v.fail("start_ns", "= {} does not come after the previous interval's end {} ({} leg)",
               s.start_ns, stance._buffer[i - 1].end_ns, kLegs[leg]);
    }
  }
}

void check_tracking(Validator& v, std::string_view name, const mato_msg_TrackingWeights& tracking) {
  if (!v.ok()) return;
  auto scope = v.field(name);
  v.finite("weight", tracking.weight);
  for (int i = 0; i < motion::kNumTrackingTerms && v.ok(); ++i) {
    auto weight_scope = v.element("weight", static_cast<std::size_t>(i));
    const char* term = motion::tracking_term_name(motion::TrackingTerm(i));
    if (tracking.weight[i] < 0.0)
      v.fail("", "= {} is negative (the {} weight)", tracking.weight[i], term);
    else if (!tracking.has_weight[i] && tracking.weight[i] != 0.0)
      v.fail("", "= {} but has_weight[{}] is false (the {} weight): set the flag or send 0",
             tracking.weight[i], i, term);
  }
}

// The whole-body limits a request may set (also on a motion it names): each with its flag.
void check_wholebody_limits(Validator& v, const mato_msg_PlanOptions& options) {
  v.finite("force_rate", options.force_rate);
  if (v.ok() && options.force_rate < 0.0)
    v.fail("force_rate", "= {} N/s is negative (0: none)", options.force_rate);
  if (v.ok() && !options.has_force_rate && options.force_rate != 0.0)
    v.fail("force_rate", "= {} but has_force_rate is false: set the flag or send 0",
           options.force_rate);
  v.finite("swing_clearance", options.swing_clearance);
  if (v.ok() && (options.swing_clearance < 0.0 || options.swing_clearance > 0.2))
    v.fail("swing_clearance", "= {} m is outside [0, 0.2]", options.swing_clearance);
  if (v.ok() && !options.has_swing_clearance && options.swing_clearance != 0.0)
    v.fail("swing_clearance", "= {} but has_swing_clearance is false: set the flag or send 0",
           options.swing_clearance);
}

void check_residuals(Validator& v, std::string_view name, const mato_msg_Residuals& r) {
  auto scope = v.field(name);
  v.in_range("com", r.com, 0.0, kMaxResidual);
  v.in_range("ee", r.ee, 0.0, kMaxResidual);
  v.in_range("am", r.am, 0.0, kMaxResidual);
  v.in_range("orientation", r.orientation, 0.0, kMaxResidual);
  v.in_range("inertia", r.inertia, 0.0, kMaxResidual);
}

}  // namespace

std::optional<std::string> validate_wholebody_limits(const mato_msg_PlanOptions& options) {
  Validator v("PlanRequest");
  {
    auto scope = v.field("options");
    check_wholebody_limits(v, options);
  }
  return std::move(v).result();
}

std::optional<std::string> validate(const mato_msg_PlanRequest& msg) {
  Validator v("PlanRequest");
  detail::check_header(v, msg.header);
  v.non_empty("motion", msg.motion);
  v.terminated("description", msg.description);
  v.non_empty("robot", msg.robot);
  v.positive_ns("duration_ns", msg.duration_ns);
  {
    auto scope = v.field("options");
    v.positive_ns("time_step_ns", msg.options.time_step_ns);
    if (v.ok() && msg.options.time_step_ns > msg.duration_ns)
      v.fail("time_step_ns", "= {} is longer than the duration {} ns", msg.options.time_step_ns,
             msg.duration_ns);
    if (v.ok() && msg.duration_ns / msg.options.time_step_ns + 1 > mato_msg_MAX_KNOTS)
      v.fail("time_step_ns", "= {} gives {} knots over {} ns, at most {} fit",
             msg.options.time_step_ns, msg.duration_ns / msg.options.time_step_ns + 1,
             msg.duration_ns, mato_msg_MAX_KNOTS);
    v.positive("friction", msg.options.friction);
    if (v.ok() && msg.options.consensus_iterations == 0)
      v.fail("consensus_iterations", "is 0, at least 1 needed");
    if (msg.options.has_kinematic_box) {
      v.finite("kinematic_box", msg.options.kinematic_box);
      for (int i = 0; i < 3 && v.ok(); ++i)
        if (msg.options.kinematic_box[i] <= 0.0)
          v.fail("kinematic_box", "[{}] = {} is not positive", i, msg.options.kinematic_box[i]);
    }
    v.finite("max_normal_force", msg.options.max_normal_force);
    if (v.ok() && msg.options.max_normal_force < 0.0)
      v.fail("max_normal_force", "= {} is negative (0 means the planner's default)",
             msg.options.max_normal_force);
    check_wholebody_limits(v, msg.options);
    check_tracking(v, "wholebody_tracking", msg.options.wholebody_tracking);
    check_tracking(v, "first_iteration_tracking", msg.options.first_iteration_tracking);
  }
  if (v.ok()) check_schedule(v, msg.contacts, msg.duration_ns);
  if (v.ok() && !msg.initial_pose.has_position)
    v.fail("initial_pose.has_position", "is false: the initial pose needs a position");
  if (v.ok() && !msg.initial_pose.has_rpy)
    v.fail("initial_pose.has_rpy", "is false: the initial pose needs an orientation");
  check_pose_target(v, "initial_pose", msg.initial_pose);
  check_pose_target(v, "final_pose", msg.final_pose);
  v.at_most("waypoints", msg.waypoints, mato_msg_MAX_WAYPOINTS);
  for (std::uint32_t i = 0; i < msg.waypoints._length && v.ok(); ++i) {
    auto scope = v.element("waypoints", i);
    const mato_msg_Waypoint& w = msg.waypoints._buffer[i];
    if (w.time_ns <= 0 || w.time_ns >= msg.duration_ns)
      v.fail("time_ns", "= {} is not inside (0, duration = {} ns)", w.time_ns, msg.duration_ns);
    else if (i > 0 && w.time_ns <= msg.waypoints._buffer[i - 1].time_ns)
      v.fail("time_ns", "= {} is not after waypoints[{}].time_ns = {}", w.time_ns, i - 1,
             msg.waypoints._buffer[i - 1].time_ns);
    check_pose_target(v, "pose", w.pose);
  }
  check_terrain(v, msg.terrain);
  v.finite("gravity", msg.gravity);
  v.terminated("planner_kind", msg.planner_kind);  // their values: the services' (docs/planning.md)
  v.terminated("weights", msg.weights);
  return std::move(v).result();
}

std::optional<std::string> validate(const mato_msg_PlanStatus& msg) {
  Validator v("PlanStatus");
  detail::check_header(v, msg.header);
  v.enumerator("state", msg.state, mato_msg_PLAN_CANCELLED);
  v.in_range("progress", msg.progress, 0.0, 1.0);
  v.count_in("max_iterations", msg.max_iterations, 0, kMaxConsensusIterations);
  if (v.ok() && msg.iteration > msg.max_iterations)
    v.fail("iteration", "= {} is above max_iterations = {}", msg.iteration, msg.max_iterations);
  check_residuals(v, "residuals", msg.residuals);
  v.at_most("iterations", msg.iterations, mato_msg_MAX_REPORTED_ITERATIONS);
  for (std::uint32_t i = 0; i < msg.iterations._length && v.ok(); ++i) {
    auto scope = v.element("iterations", i);
    const mato_msg_IterationSummary& it = msg.iterations._buffer[i];
    if (i > 0 && it.iteration <= msg.iterations._buffer[i - 1].iteration)
      v.fail("iteration", "= {} is not after the previous entry's {}", it.iteration,
             msg.iterations._buffer[i - 1].iteration);
    v.count_in("iteration", it.iteration, 1, kMaxConsensusIterations);
    v.in_range("cen_solve_time_s", it.cen_solve_time_s, 0.0, kMaxStatusSeconds);
    v.in_range("wbd_solve_time_s", it.wbd_solve_time_s, 0.0, kMaxStatusSeconds);
    check_residuals(v, "residuals", it.residuals);
  }
  v.terminated("error", msg.error);
  v.enumerator("phase", msg.phase, mato_msg_PLAN_PHASE_WHOLEBODY);
  v.terminated("motion", msg.motion);
  v.terminated("worker", msg.worker);
  v.count_in("queue_position", msg.queue_position, 0, kMaxPlannerLoad - 1);
  v.in_range("elapsed_s", msg.elapsed_s, 0.0, kMaxStatusSeconds);
  v.count_in("attempt", msg.attempt, 0, kMaxPlanAttempt);
  v.terminated("planner", msg.planner);
  v.terminated("note", msg.note);
  return std::move(v).result();
}

std::optional<std::string> validate(const mato_msg_PlanCancel& msg) {
  Validator v("PlanCancel");
  detail::check_header(v, msg.header);
  v.terminated("reason", msg.reason);
  return std::move(v).result();
}

}  // namespace mato::dds
