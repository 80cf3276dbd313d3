#include "mato/sim/robot_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <urdf_parser/urdf_parser.h>

#include "mato/core/error.hpp"

namespace mato::sim {

namespace {

model::SE3 to_se3(const urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  model::SE3 out;
  out.rotation = Quat(w, x, y, z).normalized().toRotationMatrix();
  out.translation = Vec3(pose.position.x, pose.position.y, pose.position.z);
  return out;
}

bool is_foot_link(const model::Robot& robot, const std::string& link) {
  for (const model::LegConfig& leg : robot.config.legs)
    if (leg.foot_frame == link) return true;
  return false;
}

CollisionShape shape_of(const urdf::Geometry& geometry, const std::string& link,
                        const std::string& urdf) {
  CollisionShape shape;
  shape.link = link;
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      shape.kind = ShapeKind::Box;
      shape.size = Vec3(box.dim.x, box.dim.y, box.dim.z);
      break;
    }
    case urdf::Geometry::SPHERE:
      shape.kind = ShapeKind::Sphere;
      shape.size = Vec3(static_cast<const urdf::Sphere&>(geometry).radius, 0.0, 0.0);
      break;
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      shape.kind = ShapeKind::Cylinder;
      shape.size = Vec3(cylinder.radius, cylinder.length, 0.0);
      break;
    }
    default:
      fail(
          "{}: link '{}': collision meshes are not supported by the simulator (use boxes, spheres, cylinders)",
          urdf, link);
  }
  const bool positive = shape.kind == ShapeKind::Box ? (shape.size.array() > 0.0).all()
                        : shape.kind == ShapeKind::Sphere
                            ? shape.size.x() > 0.0
                            : shape.size.x() > 0.0 && shape.size.y() > 0.0;
  ensure(shape.size.allFinite() && positive,
         "{}: link '{}': collision geometry must have positive sizes", urdf, link);
  return shape;
}

}  // namespace

RobotGeometry read_robot_geometry(const model::Robot& robot) {
  const std::string& urdf_path = robot.config.urdf_path;
  const model::Model& model = robot.model;
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(urdf_path);
  ensure(urdf != nullptr, "{}: urdfdom could not parse the file", urdf_path);
  const double radius = robot.config.foot_radius;
  ensure(std::isfinite(radius) && radius > 0.0, "{}: foot_radius must be > 0, got {}",
         robot.config.yaml_path, radius);

  RobotGeometry out;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const model::Frame& frame = model.frames.at(static_cast<std::size_t>(robot.foot_frames[leg]));
    CollisionShape foot;
    foot.kind = ShapeKind::Sphere;
    foot.size = Vec3(radius, 0.0, 0.0);
    foot.body = frame.body;
    foot.placement = frame.placement;
    foot.link = frame.name;
    foot.foot = leg;
    out.shapes.push_back(foot);
  }
  std::vector<urdf::LinkSharedPtr> links;
  urdf->getLinks(links);
  // Document order is not kept by urdfdom's map; sort by name so the world is built the same
  // way every time (ODE's contact order, hence bit-exact reruns, depends on it).
  std::sort(links.begin(), links.end(),
            [](const auto& a, const auto& b) { return a->name < b->name; });
  for (const urdf::LinkSharedPtr& link : links) {
    if (is_foot_link(robot, link->name)) continue;
    for (const urdf::CollisionSharedPtr& collision : link->collision_array) {
      if (!collision || !collision->geometry) continue;
      CollisionShape shape = shape_of(*collision->geometry, link->name, urdf_path);
      const model::Frame& frame =
          model.frames.at(static_cast<std::size_t>(model.frame_index(link->name)));
      shape.body = frame.body;
      shape.placement = frame.placement * to_se3(collision->origin);
      out.shapes.push_back(shape);
    }
  }

  out.joints.resize(static_cast<std::size_t>(model.num_joints()));
  for (int i = 1; i < model.nbodies; ++i) {
    const urdf::JointConstSharedPtr joint = urdf->getJoint(model.joint_names[i]);
    ensure(joint != nullptr, "{}: joint '{}' of the model is missing", urdf_path,
           model.joint_names[i]);
    JointPhysics physics;
    const double inf = std::numeric_limits<double>::infinity();
    physics.hard_lower = -inf;
    physics.hard_upper = inf;
    if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::PRISMATIC) {
      ensure(joint->limits != nullptr, "{}: joint '{}' has no <limit>", urdf_path, joint->name);
      physics.hard_lower = joint->limits->lower;
      physics.hard_upper = joint->limits->upper;
      ensure(physics.hard_lower < physics.hard_upper,
             "{}: joint '{}': <limit> lower {} is not below upper {}", urdf_path, joint->name,
             physics.hard_lower, physics.hard_upper);
    }
    ensure(joint->type != urdf::Joint::PRISMATIC,
           "{}: joint '{}': prismatic joints are not simulated", urdf_path, joint->name);
    if (joint->dynamics) {
      physics.damping = joint->dynamics->damping;
      physics.friction = joint->dynamics->friction;
      ensure(std::isfinite(physics.damping) && physics.damping >= 0.0 &&
                 std::isfinite(physics.friction) && physics.friction >= 0.0,
             "{}: joint '{}': <dynamics> damping and friction must be >= 0", urdf_path,
             joint->name);
    }
    out.joints[static_cast<std::size_t>(model.idx_v[i] - 6)] = physics;
  }
  return out;
}

}  // namespace mato::sim
