#include "robot_visuals.hpp"

#include <fstream>
#include <iterator>

#include <urdf_parser/urdf_parser.h>

#include "mato/core/error.hpp"

namespace mato::cli {
namespace {

// Capsules standing in for a mesh: thin enough not to hide the joints they join.
constexpr double kCapsuleRadius = 0.015;

model::SE3 to_se3(const urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  return {Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix(),
          Vec3(pose.position.x, pose.position.y, pose.position.z)};
}

// The rotation taking +z to `direction` (unit), for a capsule along it.
Mat3 z_to(const Vec3& direction) {
  return Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), direction).toRotationMatrix();
}

std::array<double, 4> colour_of(const urdf::Visual& visual) {
  if (!visual.material) return {0.7, 0.7, 0.7, 1.0};
  const urdf::Color& c = visual.material->color;
  return {c.r, c.g, c.b, c.a};
}

// A link drawn by meshes: one capsule to each child joint; a leaf a sphere of the same radius.
void add_capsules(const urdf::Link& link, const model::Frame& frame,
                  const std::array<double, 4>& rgba, std::vector<VisualShape>& shapes) {
  for (const auto& joint : link.child_joints) {
    const model::SE3 child = to_se3(joint->parent_to_joint_origin_transform);
    const double length = child.translation.norm();
    if (length < 1e-6) continue;
    const Vec3 direction = child.translation / length;
    const model::SE3 along{z_to(direction), 0.5 * child.translation};
    shapes.push_back({link.name, frame.body, frame.placement * along, ShapeKind::Capsule,
                      Vec3(kCapsuleRadius, kCapsuleRadius, length), rgba});
  }
  if (link.child_joints.empty()) {
    shapes.push_back({link.name, frame.body, frame.placement, ShapeKind::Sphere,
                      Vec3::Constant(kCapsuleRadius), rgba});
  }
}

}  // namespace

const char* shape_kind_name(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Box: return "box";
    case ShapeKind::Cylinder: return "cylinder";
    case ShapeKind::Sphere: return "sphere";
    case ShapeKind::Capsule: return "capsule";
  }
  return "box";
}

std::vector<VisualShape> robot_visuals(const std::string& urdf_path, const model::Model& model) {
  std::ifstream in(urdf_path);
  ensure(in.good(), "robot URDF '{}': cannot open", urdf_path);
  const std::string xml((std::istreambuf_iterator<char>(in)), {});
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  ensure(urdf != nullptr, "robot URDF '{}': urdfdom could not parse it", urdf_path);

  std::vector<VisualShape> shapes;
  for (const auto& [name, link] : urdf->links_) {
    ensure(model.has_frame(name), "robot URDF '{}': link '{}' is not in model '{}'", urdf_path,
           name, model.name);
    const model::Frame& frame = model.frames[static_cast<std::size_t>(model.frame_index(name))];
    bool drawn_as_capsules = false;  // once, however many meshes the link has
    for (const auto& visual : link->visual_array) {
      if (!visual || !visual->geometry) continue;
      const model::SE3 placement = frame.placement * to_se3(visual->origin);
      const std::array<double, 4> rgba = colour_of(*visual);
      switch (visual->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(*visual->geometry);
          shapes.push_back({name, frame.body, placement, ShapeKind::Box,
                            Vec3(box.dim.x, box.dim.y, box.dim.z), rgba});
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& c = static_cast<const urdf::Cylinder&>(*visual->geometry);
          shapes.push_back({name, frame.body, placement, ShapeKind::Cylinder,
                            Vec3(c.radius, c.radius, c.length), rgba});
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& s = static_cast<const urdf::Sphere&>(*visual->geometry);
          shapes.push_back(
              {name, frame.body, placement, ShapeKind::Sphere, Vec3::Constant(s.radius), rgba});
          break;
        }
        case urdf::Geometry::MESH:
          if (!drawn_as_capsules) add_capsules(*link, frame, rgba, shapes);
          drawn_as_capsules = true;
          break;
      }
    }
  }
  return shapes;
}

}  // namespace mato::cli
