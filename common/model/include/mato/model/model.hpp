#pragma once
// The kinematic tree of a floating-base robot (Pinocchio-style Model; pair it with a Data
// workspace). A Model is built once by the URDF loader and then only read: share it as
// `const Model&`. Copy it if you need a different gravity.
//
// Structure:
//   body 0 is the floating base (the URDF root link), attached to the world by a free-flyer
//   joint (joint 0, "root_joint"); bodies 1..nbodies-1 each hang from their parent body by one
//   single-dof joint (revolute, continuous or prismatic). Bodies are in depth-first order, so
//   parents[i] < i and the subtree of body i is bodies i..subtree_last[i].
//   Links attached by fixed joints are merged into the moving body they hang from (their
//   inertia is added to it) and kept as frames.
//
// Coordinates (see docs/model.md):
//   q = [p (3, world), quaternion x y z w (4, base to world), joints (nbodies - 1)]
//   v = [base linear velocity dp/dt (3, world), base angular velocity (3, world), joint rates]
//   nq = nv + 1.
#include <limits>
#include <string>
#include <vector>

#include "mato/core/error.hpp"
#include "mato/model/spatial.hpp"

namespace mato::model {

using BodyIndex = int;
using FrameIndex = int;

enum class JointType { FreeFlyer, Revolute, Continuous, Prismatic };

// Axis of a single-dof joint, with a fast path when it is a (signed) coordinate axis.
enum class AxisKind { X, Y, Z, General };

enum class FrameType {
  Link,        // a URDF link (a moving body's own frame, or a link merged through fixed joints)
  FixedJoint,  // a URDF fixed joint (same placement as its child link)
  Joint,       // a URDF movable joint (its frame is its child body's frame)
};

template <typename S> struct FrameTpl {
  std::string name;
  BodyIndex body = 0;  // moving body the frame is rigidly attached to
  SE3T<S> placement;   // frame in the body frame
  FrameType type = FrameType::Link;

  template <typename NewS> FrameTpl<NewS> cast() const {
    return {name, body, placement.template cast<NewS>(), type};
  }
};

template <typename S> struct ModelTpl {
  std::string name;
  int nq = 7;
  int nv = 6;
  int nbodies = 1;

  // Per body / joint i (index 0 = floating base and its free-flyer joint).
  std::vector<std::string> body_names;   // URDF link name of the moving body
  std::vector<std::string> joint_names;  // URDF joint name ("root_joint" for 0)
  std::vector<BodyIndex> parents;        // parents[0] = -1
  std::vector<JointType> joint_types;
  std::vector<Vec3T<S>> joint_axes;  // unit axis in the joint (= child body) frame
  std::vector<AxisKind> axis_kinds;
  std::vector<S> axis_signs;              // +-1 for X/Y/Z kinds
  std::vector<SE3T<S>> joint_placements;  // joint frame in the parent body frame, q = 0
  std::vector<InertiaT<S>> inertias;      // body inertia in the body frame, fixed links merged
  std::vector<int> idx_q;                 // first configuration index of joint i
  std::vector<int> idx_v;                 // first velocity index of joint i
  std::vector<BodyIndex> subtree_last;    // last body of the depth-first subtree of i

  // Per velocity dof: parent dof in the tree (-1 for the first base dof). Base dofs form a
  // chain 0..5; a joint's parent dof is the last dof of its parent body.
  std::vector<int> dof_parents;

  // Limits. Position limits are per configuration entry (nq; +-inf for the base and
  // continuous joints), velocity and effort per velocity entry (nv; inf for the base).
  // With a RobotConfig these are the YAML operating limits (checked to lie inside the URDF's).
  VecXT<S> lower_position_limit;
  VecXT<S> upper_position_limit;
  VecXT<S> velocity_limit;
  VecXT<S> effort_limit;
  // Reflected rotor inertia added to M's joint diagonal (nv; zero for the base).
  VecXT<S> armature;

  std::vector<FrameTpl<S>> frames;
  Vec3T<S> gravity = Vec3T<S>(S(0), S(0), S(-9.81));

  int num_joints() const { return nbodies - 1; }

  // Index of the frame called `name` (links, fixed joints, movable joints); throws
  // mato::Error naming the missing frame.
  FrameIndex frame_index(const std::string& frame_name) const;
  bool has_frame(const std::string& frame_name) const;
  // Body whose joint is the URDF joint `joint_name`; throws if absent or fixed.
  BodyIndex body_of_joint(const std::string& joint_name) const;

  // Same model with another scalar (e.g. ceres::Jet) for automatic differentiation.
  template <typename NewS> ModelTpl<NewS> cast() const;
};

using Model = ModelTpl<double>;
using Frame = FrameTpl<double>;

// ---------------------------------------------------------------------------------------------

template <typename S> FrameIndex ModelTpl<S>::frame_index(const std::string& frame_name) const {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].name == frame_name) return static_cast<FrameIndex>(i);
  }
  fail("model '{}': no frame named '{}'", name, frame_name);
}

template <typename S> bool ModelTpl<S>::has_frame(const std::string& frame_name) const {
  for (const auto& f : frames) {
    if (f.name == frame_name) return true;
  }
  return false;
}

template <typename S> BodyIndex ModelTpl<S>::body_of_joint(const std::string& joint_name) const {
  for (int i = 1; i < nbodies; ++i) {
    if (joint_names[i] == joint_name) return i;
  }
  fail("model '{}': no movable joint named '{}'", name, joint_name);
}

template <typename S> template <typename NewS> ModelTpl<NewS> ModelTpl<S>::cast() const {
  ModelTpl<NewS> out;
  out.name = name;
  out.nq = nq;
  out.nv = nv;
  out.nbodies = nbodies;
  out.body_names = body_names;
  out.joint_names = joint_names;
  out.parents = parents;
  out.joint_types = joint_types;
  out.axis_kinds = axis_kinds;
  out.idx_q = idx_q;
  out.idx_v = idx_v;
  out.subtree_last = subtree_last;
  out.dof_parents = dof_parents;
  for (const auto& a : joint_axes) out.joint_axes.push_back(a.template cast<NewS>());
  for (const auto& s : axis_signs) out.axis_signs.push_back(NewS(s));
  for (const auto& p : joint_placements) out.joint_placements.push_back(p.template cast<NewS>());
  for (const auto& y : inertias) out.inertias.push_back(y.template cast<NewS>());
  for (const auto& f : frames) out.frames.push_back(f.template cast<NewS>());
  out.lower_position_limit = lower_position_limit.template cast<NewS>();
  out.upper_position_limit = upper_position_limit.template cast<NewS>();
  out.velocity_limit = velocity_limit.template cast<NewS>();
  out.effort_limit = effort_limit.template cast<NewS>();
  out.armature = armature.template cast<NewS>();
  out.gravity = gravity.template cast<NewS>();
  return out;
}

}  // namespace mato::model
