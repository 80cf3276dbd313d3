#include "mato/centroidal/problem.hpp"

#include <cmath>

#include "mato/centroidal/rotation.hpp"
#include "mato/core/error.hpp"
#include "mato/model/algorithms.hpp"
#include "robot_configuration.hpp"

namespace mato::centroidal {

RobotFacts robot_facts(const model::Robot& robot) {
  const model::Model& m = robot.model;
  ensure(m.nq == motion::kConfigSize,
         "centroidal: robot '{}' has nq = {}, expected a 12-joint quadruped ({})",
         robot.config.robot, m.nq, motion::kConfigSize);
  RobotFacts facts;
  facts.name = robot.config.robot;
  facts.foot_radius = robot.config.foot_radius;
  facts.standing_joints =
      Eigen::Map<const motion::JointVector>(robot.config.standing_joints.data());
  const Vec3 base(0.0, 0.0, robot.config.standing_base_height);
  const VecX q = detail::configuration(base, Vec3::Zero(), facts.standing_joints);
  model::Data data(m);
  facts.mass = model::total_mass(m);
  facts.standing_inertia = model::composite_inertia_at_com(m, data, q);
  const Vec3 com = model::center_of_mass(m, data, q);
  facts.standing_com = com - base;
  model::forward_kinematics(m, data, q);
  for (int j = 0; j < kNumLegs; ++j) {
    const Vec3 centre =
        model::frame_placement(m, data, robot.foot_frames[static_cast<std::size_t>(j)]).translation;
    facts.nominal_feet.col(j) = centre - Vec3(0.0, 0.0, facts.foot_radius) - com;
  }
  return facts;
}

namespace {

// CoM of the robot with the base at the origin, level, in the given joint configuration.
Vec3 com_offset(const model::Robot& robot, const motion::JointVector& joints) {
  model::Data data(robot.model);
  return model::center_of_mass(robot.model, data,
                               detail::configuration(Vec3::Zero(), Vec3::Zero(), joints));
}

// The spec loader accepts stance footholds up to this far off the terrain (the numbers of a YAML
// file are rounded); (3k) needs them on it.
constexpr double kFootholdTolerance = 0.005;  // m

void put_stance_feet_on_terrain(const motion::MotionSpec& spec, int knot,
                                motion::LegVectors& feet) {
  const motion::ContactSet contacts = spec.contacts_at_knot(knot);
  for (int j = 0; j < kNumLegs; ++j) {
    if (!contacts[static_cast<std::size_t>(j)]) continue;
    const motion::TerrainPoint ground = spec.terrain.at(feet(0, j), feet(1, j));
    if (ground.supported && std::abs(feet(2, j) - ground.height) <= kFootholdTolerance)
      feet(2, j) = ground.height;
  }
}

}  // namespace

CentroidalProblem make_problem(const motion::MotionSpec& spec, const model::Robot& robot) {
  ensure(spec.robot == robot.config.robot,
         "centroidal: motion '{}' is for robot '{}', got the model of '{}'", spec.name, spec.robot,
         robot.config.robot);
  CentroidalProblem problem;
  problem.spec = spec;
  problem.robot = robot_facts(robot);
  problem.time_step = spec.options.time_step;
  problem.knots = spec.knot_count();
  ensure(problem.knots >= 2, "centroidal: motion '{}' has {} knot(s); it needs at least two",
         spec.name, problem.knots);
  for (int k = 0; k < problem.knots; ++k) problem.contacts.push_back(spec.contacts_at_knot(k));

  const auto add_target = [&](int knot, motion::Pose pose) {
    const motion::JointVector joints = pose.joints.value_or(problem.robot.standing_joints);
    if (pose.feet) put_stance_feet_on_terrain(spec, knot, *pose.feet);
    problem.targets.push_back({knot, pose, com_offset(robot, joints)});
  };
  add_target(0, spec.initial);
  for (const motion::Waypoint& waypoint : spec.waypoints) {
    const int knot = static_cast<int>(std::lround(waypoint.time / spec.options.time_step));
    ensure(knot > 0 && knot < problem.knots - 1,
           "centroidal: motion '{}': waypoint at t = {} s is not inside the horizon", spec.name,
           waypoint.time);
    add_target(knot, waypoint.pose);
  }
  add_target(problem.knots - 1, spec.final);

  ensure(spec.initial.position && spec.initial.rpy,
         "centroidal: motion '{}': the initial pose needs position and rpy", spec.name);
  const motion::JointVector joints0 = spec.initial.joints.value_or(problem.robot.standing_joints);
  const VecX q0 = detail::configuration(*spec.initial.position, *spec.initial.rpy, joints0);
  model::Data data(robot.model);
  problem.initial_inertia = model::composite_inertia_at_com(robot.model, data, q0);
  problem.initial_com = model::center_of_mass(robot.model, data, q0);
  const Mat3 R0 = rotation_from_rpy(*spec.initial.rpy);
  problem.initial_ellipsoid =
      fit_ellipsoid(problem.initial_inertia, problem.robot.mass, R0, *spec.initial.rpy);
  problem.ellipsoid_offset = R0.transpose() * rotation_from_rpy(problem.initial_ellipsoid.rpy);
  return problem;
}

}  // namespace mato::centroidal
