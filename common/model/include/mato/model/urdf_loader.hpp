#pragma once
// Building a Model from a URDF (urdfdom).
//
// Rules:
//  * the URDF must be one tree (one root link, each link with at most one parent joint);
//    the root link becomes the floating base;
//  * joints: revolute, continuous (one q entry, unbounded), prismatic, fixed; floating, planar
//    and mimic joints are refused;
//  * links behind fixed joints are merged into the moving body they hang from (inertia added),
//    and every link and every joint stays reachable as a frame by name;
//  * inertia policy: every <inertial> must have mass > 0 and a rotational inertia that is
//    positive definite and satisfies the triangle inequality of its principal moments
//    (I1 + I2 >= I3); physically invalid inertias are refused, never repaired. Links without
//    <inertial> are massless frames; a movable joint whose whole subtree is massless is refused
//    (its mass-matrix row would vanish);
//  * joint order: with a RobotConfig, the YAML leg order (abad, hip, knee per leg), every
//    movable URDF joint must be listed and a joint must come after its parent joint; without
//    one, depth-first in URDF document order (children of a link in the order their joints
//    appear in the file).
#include <string>

#include "mato/model/model.hpp"
#include "mato/model/robot_config.hpp"

namespace mato::model {

// Any floating-base tree; default (URDF) limits, zero armature.
Model build_model(const std::string& urdf_path);
Model build_model_from_string(const std::string& urdf_xml, const std::string& source_name);

// Joint order, limits and armature from the robot config; checks that every joint and foot
// frame named in the config exists and that its limits lie inside the URDF's.
Model build_model(const std::string& urdf_path, const RobotConfig& config);
Model build_model_from_string(const std::string& urdf_xml, const std::string& source_name,
                              const RobotConfig& config);

struct Robot {
  RobotConfig config;
  Model model;
  std::array<FrameIndex, kNumLegs> foot_frames{};  // in leg order
};

// Reads <robot>.yaml, then the URDF it names.
Robot load_robot(const std::string& yaml_path);

}  // namespace mato::model
