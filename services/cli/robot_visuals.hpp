#pragma once
// The robot's visual shapes for `mato view`: every URDF <visual> box, cylinder and sphere,
// placed on the moving body of the mato::model::Model it belongs to (links behind fixed joints
// are merged into a body there, and stay frames). A link drawn by a mesh (files `mato view`
// does not read) is drawn as capsules from its origin to each child joint instead, so the
// replay shows the kinematic chain whatever the URDF's art.
#include <array>
#include <string>
#include <vector>

#include "mato/model/model.hpp"

namespace mato::cli {

enum class ShapeKind { Box, Cylinder, Sphere, Capsule };
const char* shape_kind_name(ShapeKind kind);

struct VisualShape {
  std::string link;           // URDF link it is drawn for
  model::BodyIndex body = 0;  // moving body it rides on
  model::SE3 placement =
      model::SE3::Identity();  // shape in the body frame; cylinder and capsule along z
  ShapeKind kind = ShapeKind::Box;
  Vec3 size =
      Vec3::Zero();  // box: edges; cylinder, capsule: (radius, radius, length); sphere: (r, r, r)
  std::array<double, 4> rgba{0.7, 0.7, 0.7, 1.0};  // the URDF material's colour, else grey
};

// Throws mato::Error naming the URDF when it cannot be parsed or names a link the model lacks.
std::vector<VisualShape> robot_visuals(const std::string& urdf_path, const model::Model& model);

}  // namespace mato::cli
