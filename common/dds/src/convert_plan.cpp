#include "mato/dds/convert_plan.hpp"

#include "convert_detail.hpp"
#include "mato/dds/validate.hpp"

namespace mato::dds {

using namespace detail;

namespace {

template <typename Derived>
void set_optional(const std::optional<Derived>& from, bool& has,
                  double (&to)[Derived::SizeAtCompileTime]) {
  has = from.has_value();
  if (has) copy_to(*from, to);
}

mato_msg_PoseTarget pose_to_msg(const motion::Pose& pose) {
  mato_msg_PoseTarget out{};
  set_optional(pose.position, out.has_position, out.position);
  set_optional(pose.rpy, out.has_rpy, out.rpy);
  set_optional(pose.linear_velocity, out.has_linear_velocity, out.linear_velocity);
  set_optional(pose.angular_velocity, out.has_angular_velocity, out.angular_velocity);
  set_optional(pose.joints, out.has_joints, out.joints);
  out.has_feet = pose.feet.has_value();
  if (out.has_feet) copy_to(*pose.feet, out.feet);
  return out;
}

motion::Pose pose_from_msg(const mato_msg_PoseTarget& in) {
  motion::Pose pose;
  if (in.has_position) pose.position = vec3_of(in.position);
  if (in.has_rpy) pose.rpy = vec3_of(in.rpy);
  if (in.has_linear_velocity) pose.linear_velocity = vec3_of(in.linear_velocity);
  if (in.has_angular_velocity) pose.angular_velocity = vec3_of(in.angular_velocity);
  if (in.has_joints) {
    motion::JointVector joints;
    copy_from(in.joints, joints);
    pose.joints = joints;
  }
  if (in.has_feet) pose.feet = legs_of(in.feet);
  return pose;
}

mato_msg_Rectangle rectangle_to_msg(const motion::Rectangle& r) {
  return {r.x_min, r.x_max, r.y_min, r.y_max};
}
motion::Rectangle rectangle_from_msg(const mato_msg_Rectangle& r) {
  return {r.x_min, r.x_max, r.y_min, r.y_max};
}

void check_fits(std::size_t count, std::uint32_t bound, std::string_view what,
                std::string_view motion) {
  ensure(count <= bound, "motion '{}': {} {} do not fit a PlanRequest (at most {})", motion, count,
         what, bound);
}

void terrain_to_msg(const motion::Terrain& terrain, mato_msg_TerrainSpec& out,
                    std::string_view motion) {
  check_fits(terrain.boxes.size(), mato_msg_MAX_TERRAIN_PARTS, "terrain boxes", motion);
  check_fits(terrain.inclines.size(), mato_msg_MAX_TERRAIN_PARTS, "terrain inclines", motion);
  check_fits(terrain.gaps.size(), mato_msg_MAX_TERRAIN_PARTS, "terrain gaps", motion);
  out.has_ground = terrain.has_ground;
  out.ground_height = terrain.ground_height;
  resize(out.boxes, static_cast<std::uint32_t>(terrain.boxes.size()));
  for (std::size_t i = 0; i < terrain.boxes.size(); ++i)
    out.boxes._buffer[i] = {rectangle_to_msg(terrain.boxes[i].area), terrain.boxes[i].height};
  resize(out.inclines, static_cast<std::uint32_t>(terrain.inclines.size()));
  for (std::size_t i = 0; i < terrain.inclines.size(); ++i) {
    const motion::TerrainIncline& in = terrain.inclines[i];
    mato_msg_TerrainIncline& o = out.inclines._buffer[i];
    o.area = rectangle_to_msg(in.area);
    copy_to(in.origin, o.origin);
    o.angle = in.angle;
    o.heading = in.heading;
  }
  resize(out.gaps, static_cast<std::uint32_t>(terrain.gaps.size()));
  for (std::size_t i = 0; i < terrain.gaps.size(); ++i)
    out.gaps._buffer[i] = {rectangle_to_msg(terrain.gaps[i].area)};
}

motion::Terrain terrain_from_msg(const mato_msg_TerrainSpec& in) {
  motion::Terrain terrain;
  terrain.has_ground = in.has_ground;
  terrain.ground_height = in.ground_height;
  for (const auto& box : elements(in.boxes))
    terrain.boxes.push_back({rectangle_from_msg(box.area), box.height});
  for (const auto& incline : elements(in.inclines))
    terrain.inclines.push_back({rectangle_from_msg(incline.area), vec3_of(incline.origin),
                                incline.angle, incline.heading});
  for (const auto& gap : elements(in.gaps)) terrain.gaps.push_back({rectangle_from_msg(gap.area)});
  return terrain;
}

void copy_to(const motion::WholeBodyTracking& from, mato_msg_TrackingWeights& to) {
  static_assert(motion::kNumTrackingTerms == sizeof(to.weight) / sizeof(double));
  static_assert(motion::kNumTrackingTerms == sizeof(to.has_weight) / sizeof(bool));
  for (int i = 0; i < motion::kNumTrackingTerms; ++i) {
    const std::optional<double>& weight = from.weights[static_cast<std::size_t>(i)];
    to.has_weight[i] = weight.has_value();
    to.weight[i] = weight.value_or(0.0);
  }
}

motion::WholeBodyTracking tracking_of(const mato_msg_TrackingWeights& in) {
  motion::WholeBodyTracking out;
  for (int i = 0; i < motion::kNumTrackingTerms; ++i)
    if (in.has_weight[i]) out.weights[static_cast<std::size_t>(i)] = in.weight[i];
  return out;
}

}  // namespace

Sample<mato_msg_PlanRequest> to_msg(const motion::MotionSpec& spec, std::uint64_t plan_id) {
  Sample<mato_msg_PlanRequest> sample;
  mato_msg_PlanRequest& msg = sample.get();
  msg.plan_id = plan_id;
  assign(msg.motion, spec.name, "PlanRequest.motion");
  assign(msg.description, spec.description, "PlanRequest.description");
  assign(msg.robot, spec.robot, "PlanRequest.robot");
  msg.duration_ns = ns_of(spec.duration);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::vector<motion::Interval>& stance = spec.contacts.stance(leg);
    check_fits(stance.size(), mato_msg_MAX_CONTACT_PHASES,
               fmt::format("stance intervals of leg {}", motion::leg_name(leg)), spec.name);
    auto& out = msg.contacts[leg].stance;
    resize(out, static_cast<std::uint32_t>(stance.size()));
    for (std::size_t i = 0; i < stance.size(); ++i)
      out._buffer[i] = {ns_of(stance[i].start), ns_of(stance[i].end)};
  }
  msg.initial_pose = pose_to_msg(spec.initial);
  msg.final_pose = pose_to_msg(spec.final);
  check_fits(spec.waypoints.size(), mato_msg_MAX_WAYPOINTS, "waypoints", spec.name);
  resize(msg.waypoints, static_cast<std::uint32_t>(spec.waypoints.size()));
  for (std::size_t i = 0; i < spec.waypoints.size(); ++i)
    msg.waypoints._buffer[i] = {ns_of(spec.waypoints[i].time), pose_to_msg(spec.waypoints[i].pose)};
  terrain_to_msg(spec.terrain, msg.terrain, spec.name);
  copy_to(spec.gravity, msg.gravity);
  msg.options.ellipsoid = spec.options.ellipsoid;
  msg.options.time_step_ns = ns_of(spec.options.time_step);
  msg.options.friction = spec.options.friction;
  ensure(spec.options.consensus_iterations >= 0, "motion '{}': consensus_iterations {} is negative",
         spec.name, spec.options.consensus_iterations);
  msg.options.consensus_iterations = static_cast<std::uint32_t>(spec.options.consensus_iterations);
  msg.options.has_kinematic_box = spec.options.kinematic_box.has_value();
  if (spec.options.kinematic_box) copy_to(*spec.options.kinematic_box, msg.options.kinematic_box);
  msg.options.max_normal_force = spec.options.max_normal_force.value_or(0.0);
  msg.options.has_force_rate = spec.options.force_rate.has_value();
  msg.options.force_rate = spec.options.force_rate.value_or(0.0);
  msg.options.has_swing_clearance = spec.options.swing_clearance.has_value();
  msg.options.swing_clearance = spec.options.swing_clearance.value_or(0.0);
  copy_to(spec.options.wholebody_tracking, msg.options.wholebody_tracking);
  copy_to(spec.options.first_iteration_tracking, msg.options.first_iteration_tracking);
  return sample;
}

void apply_wholebody_limits(const mato_msg_PlanOptions& msg, motion::MotionOptions& options) {
  if (std::optional<std::string> error = validate_wholebody_limits(msg)) throw Error(*error);
  if (msg.has_force_rate) options.force_rate = msg.force_rate;
  if (msg.has_swing_clearance) options.swing_clearance = msg.swing_clearance;
}

motion::MotionSpec from_msg(const mato_msg_PlanRequest& msg) {
  ensure_valid(msg);
  motion::MotionSpec spec;
  spec.name = text_of(msg.motion);
  spec.description = text_of(msg.description);
  spec.robot = text_of(msg.robot);
  spec.duration = seconds_of(msg.duration_ns);
  spec.options.ellipsoid = msg.options.ellipsoid;
  spec.options.time_step = seconds_of(msg.options.time_step_ns);
  spec.options.friction = msg.options.friction;
  spec.options.consensus_iterations = static_cast<int>(msg.options.consensus_iterations);
  if (msg.options.has_kinematic_box)
    spec.options.kinematic_box = vec3_of(msg.options.kinematic_box);
  if (msg.options.max_normal_force > 0.0)
    spec.options.max_normal_force = msg.options.max_normal_force;
  apply_wholebody_limits(msg.options, spec.options);
  spec.options.wholebody_tracking = tracking_of(msg.options.wholebody_tracking);
  spec.options.first_iteration_tracking = tracking_of(msg.options.first_iteration_tracking);
  std::array<std::vector<motion::Interval>, kNumLegs> stance;
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (const auto& interval : elements(msg.contacts[leg].stance))
      stance[static_cast<std::size_t>(leg)].push_back(
          {seconds_of(interval.start_ns), seconds_of(interval.end_ns)});
  try {
    spec.contacts =
        motion::ContactSchedule(std::move(stance), spec.duration, spec.options.time_step);
  } catch (const std::exception& e) {
    throw Error(with_context("PlanRequest.contacts", e));
  }
  spec.initial = pose_from_msg(msg.initial_pose);
  spec.final = pose_from_msg(msg.final_pose);
  for (const auto& waypoint : elements(msg.waypoints))
    spec.waypoints.push_back({seconds_of(waypoint.time_ns), pose_from_msg(waypoint.pose)});
  spec.terrain = terrain_from_msg(msg.terrain);
  spec.gravity = vec3_of(msg.gravity);
  return spec;
}

mato_msg_Residuals to_msg(const motion::ConsensusResiduals& residuals) {
  return {residuals.com, residuals.ee, residuals.am, residuals.orientation, residuals.inertia};
}

motion::ConsensusResiduals from_msg(const mato_msg_Residuals& msg) {
  return {msg.com, msg.ee, msg.am, msg.orientation, msg.inertia};
}

}  // namespace mato::dds
