#pragma once
// What the simulator needs from the URDF beyond mato::model's Model: collision shapes, the hard
// joint limits (the Model carries the YAML's operating limits) and the joints' <dynamics>.
// Read with urdfdom from the robot's URDF and attached to the Model's bodies by frame name.
#include <string>
#include <vector>

#include "mato/model/spatial.hpp"
#include "mato/model/urdf_loader.hpp"

namespace mato::sim {

enum class ShapeKind { Box, Sphere, Cylinder };

struct CollisionShape {
  ShapeKind kind = ShapeKind::Box;
  Vec3 size = Vec3::Zero();   // box: full lengths x y z; sphere: (radius, 0, 0); cylinder: (radius,
                              // length, 0), axis z
  model::BodyIndex body = 0;  // moving body (Model index) the shape is attached to
  model::SE3 placement;       // shape frame in the body frame
  std::string link;           // URDF link it came from
  int foot = -1;              // leg index for the feet, -1 otherwise
};

struct JointPhysics {
  double hard_lower = 0.0;  // rad, URDF <limit>
  double hard_upper = 0.0;
  double damping = 0.0;   // N m s/rad, URDF <dynamics damping>
  double friction = 0.0;  // N m, URDF <dynamics friction> (Coulomb)
};

struct RobotGeometry {
  std::vector<CollisionShape> shapes;  // feet first (leg order), then the URDF's other shapes
  std::vector<JointPhysics> joints;    // per joint, in the model's joint order (v index - 6)
};

// Feet: spheres of the YAML's foot_radius centred on the foot frames (the URDF's own collision
// on those links is ignored). Other URDF collision boxes, spheres and cylinders are kept; a mesh
// is an error (no mesh collider here). Throws mato::Error naming the link or joint.
RobotGeometry read_robot_geometry(const model::Robot& robot);

}  // namespace mato::sim
