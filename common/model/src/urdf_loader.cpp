#include "mato/model/urdf_loader.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <urdf_parser/urdf_parser.h>

#include "inertia_check.hpp"
#include "urdf_structure.hpp"

namespace mato::model {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

SE3 to_se3(const urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  const Eigen::Quaterniond rotation = Eigen::Quaterniond(w, x, y, z).normalized();
  return {rotation.toRotationMatrix(), Vec3(pose.position.x, pose.position.y, pose.position.z)};
}

bool is_movable(const urdf::Joint& joint) { return joint.type != urdf::Joint::FIXED; }

// Where a URDF link ended up: the moving body it is part of and its frame in that body.
struct LinkPlacement {
  BodyIndex body = 0;
  SE3 placement = SE3::Identity();
};

class ModelBuilder {
 public:
  ModelBuilder(const std::string& xml, std::string source, const RobotConfig* config)
      : source_(std::move(source)), config_(config),
        tree_(detail::read_urdf_structure(xml, source_)) {
    urdf_ = urdf::parseURDF(xml);
    ensure(urdf_ != nullptr, "{}: urdfdom could not parse the URDF (its message is printed above)",
           source_);
    check_numbers();
  }

  Model build() {
    check_joint_types();
    choose_joint_order();
    place_links();
    init_tree();
    add_inertias();
    add_frames();
    set_limits();
    check_mass_distribution();
    return std::move(model_);
  }

 private:
  const urdf::Joint& joint(const std::string& name) const { return *urdf_->joints_.at(name); }
  int line(const std::string& joint_name) const { return tree_.joints.at(joint_name).line; }
  const std::string& yaml() const { return config_->yaml_path; }

  // Every number the model takes from the file is finite, and no joint's limits are inverted.
  void check_numbers() const {
    auto finite_pose = [&](const urdf::Pose& pose, const std::string& where) {
      double x = 0, y = 0, z = 0, w = 1;
      pose.rotation.getQuaternion(x, y, z, w);
      const std::array<std::pair<const char*, double>, 7> fields = {{{"xyz x", pose.position.x},
                                                                     {"xyz y", pose.position.y},
                                                                     {"xyz z", pose.position.z},
                                                                     {"rpy (quaternion x)", x},
                                                                     {"rpy (quaternion y)", y},
                                                                     {"rpy (quaternion z)", z},
                                                                     {"rpy (quaternion w)", w}}};
      for (const auto& [field, value] : fields)
        if (!std::isfinite(value))
          fail("{}: {} <origin> {} is {}, not a finite number", source_, where, field, value);
    };
    for (const auto& [name, link] : urdf_->links_) {
      if (!link || !link->inertial) continue;
      const urdf::Inertial& in = *link->inertial;
      const std::string where = fmt::format("link '{}' <inertial>", name);
      const std::array<std::pair<const char*, double>, 7> fields = {{{"mass", in.mass},
                                                                     {"ixx", in.ixx},
                                                                     {"ixy", in.ixy},
                                                                     {"ixz", in.ixz},
                                                                     {"iyy", in.iyy},
                                                                     {"iyz", in.iyz},
                                                                     {"izz", in.izz}}};
      for (const auto& [field, value] : fields)
        if (!std::isfinite(value))
          fail("{}: {} {} is {}, not a finite number", source_, where, field, value);
      finite_pose(in.origin, where);
    }
    for (const auto& [name, j] : urdf_->joints_) {
      if (!j) continue;
      const std::string where = fmt::format("line {}: joint '{}'", line(name), name);
      finite_pose(j->parent_to_joint_origin_transform, where);
      const std::array<std::pair<const char*, double>, 3> axis = {
          {{"x", j->axis.x}, {"y", j->axis.y}, {"z", j->axis.z}}};
      for (const auto& [field, value] : axis)
        if (!std::isfinite(value))
          fail("{}: {} <axis> {} is {}, not a finite number", source_, where, field, value);
      if (!j->limits) continue;
      const urdf::JointLimits& l = *j->limits;
      const std::array<std::pair<const char*, double>, 4> limits = {
          {{"lower", l.lower}, {"upper", l.upper}, {"effort", l.effort}, {"velocity", l.velocity}}};
      for (const auto& [field, value] : limits)
        if (!std::isfinite(value))
          fail("{}: {} <limit> {} is {}, not a finite number", source_, where, field, value);
      if ((j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::PRISMATIC) &&
          l.lower > l.upper)
        fail("{}: {} <limit> lower {} is above upper {} (inverted limits)", source_, where, l.lower,
             l.upper);
    }
  }

  void check_joint_types() const {
    for (const auto& [name, entry] : tree_.joints) {
      const urdf::Joint& j = joint(name);
      switch (j.type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC:
        case urdf::Joint::FIXED: break;
        default:
          fail(
              "{}:{}: joint '{}': only revolute, continuous, prismatic and fixed joints are "
              "supported (the floating base is added at the root link)",
              source_, entry.line, name);
      }
      if (j.mimic)
        fail("{}:{}: joint '{}': mimic joints are not supported", source_, entry.line, name);
    }
  }

  // Movable joints in q/v order.
  void choose_joint_order() {
    if (config_ == nullptr) {
      depth_first_movable(tree_.root);
      return;
    }
    ensure(config_->base_link == tree_.root,
           "{}: base_link '{}' is not the root link of {} (the root is '{}')", yaml(),
           config_->base_link, source_, tree_.root);
    for (std::size_t l = 0; l < config_->legs.size(); ++l) {
      for (std::size_t k = 0; k < kJointsPerLeg; ++k) {
        const std::string& name = config_->legs[l].joints[k];
        if (!tree_.joints.contains(name)) {
          fail("{}: legs[{}].joints[{}] = '{}' is not a joint of {}", yaml(), l, k, name, source_);
        }
        if (!is_movable(joint(name))) {
          fail("{}: legs[{}].joints[{}] = '{}' is a fixed joint in {} (line {})", yaml(), l, k,
               name, source_, line(name));
        }
        order_.push_back(name);
      }
    }
    for (const auto& [name, entry] : tree_.joints) {
      if (is_movable(joint(name)) &&
          std::find(order_.begin(), order_.end(), name) == order_.end()) {
        fail("{}:{}: movable joint '{}' is not listed in the legs of {}", source_, entry.line, name,
             yaml());
      }
    }
  }

  void depth_first_movable(const std::string& link) {
    const auto it = tree_.child_joints.find(link);
    if (it == tree_.child_joints.end()) return;
    for (const auto& name : it->second) {
      if (is_movable(joint(name))) order_.push_back(name);
      depth_first_movable(tree_.joints.at(name).child);
    }
  }

  // Body of every link and its placement in that body.
  void place_links() {
    std::map<std::string, BodyIndex> body_of_child;
    for (std::size_t k = 0; k < order_.size(); ++k) {
      body_of_child[tree_.joints.at(order_[k]).child] = static_cast<BodyIndex>(k + 1);
    }
    links_[tree_.root] = {0, SE3::Identity()};
    std::vector<std::string> stack{tree_.root};
    while (!stack.empty()) {
      const std::string link = stack.back();
      stack.pop_back();
      const LinkPlacement here = links_.at(link);
      const auto it = tree_.child_joints.find(link);
      if (it == tree_.child_joints.end()) continue;
      for (const auto& name : it->second) {
        const urdf::Joint& j = joint(name);
        const SE3 origin = here.placement * to_se3(j.parent_to_joint_origin_transform);
        if (is_movable(j)) {
          links_[j.child_link_name] = {body_of_child.at(j.child_link_name), SE3::Identity()};
          joint_parent_[name] = {here.body, origin};
        } else {
          links_[j.child_link_name] = {here.body, origin};
        }
        stack.push_back(j.child_link_name);
      }
    }
  }

  void init_tree() {
    const int nj = static_cast<int>(order_.size());
    Model& m = model_;
    m.name = urdf_->getName();
    m.nbodies = nj + 1;
    m.nv = 6 + nj;
    m.nq = 7 + nj;
    m.body_names.push_back(tree_.root);
    m.joint_names.push_back("root_joint");
    m.parents.push_back(-1);
    m.joint_types.push_back(JointType::FreeFlyer);
    m.joint_axes.push_back(Vec3::Zero());
    m.axis_kinds.push_back(AxisKind::General);
    m.axis_signs.push_back(1.0);
    m.joint_placements.push_back(SE3::Identity());
    m.idx_q.push_back(0);
    m.idx_v.push_back(0);
    for (int k = 0; k < nj; ++k) {
      const std::string& name = order_[k];
      const urdf::Joint& j = joint(name);
      const LinkPlacement& parent = joint_parent_.at(name);
      const BodyIndex body = k + 1;
      if (parent.body >= body) {
        fail(
            "{}: joint '{}' is listed before its parent joint '{}': list each leg's joints from "
            "the base outwards",
            config_ ? yaml() : source_, name, order_[parent.body - 1]);
      }
      m.body_names.push_back(j.child_link_name);
      m.joint_names.push_back(name);
      m.parents.push_back(parent.body);
      m.joint_types.push_back(j.type == urdf::Joint::REVOLUTE     ? JointType::Revolute
                              : j.type == urdf::Joint::CONTINUOUS ? JointType::Continuous
                                                                  : JointType::Prismatic);
      Vec3 axis(j.axis.x, j.axis.y, j.axis.z);
      if (!(axis.norm() > 1e-9))
        fail("{}:{}: joint '{}' has a zero axis", source_, line(name), name);
      axis.normalize();
      set_axis(axis);
      m.joint_placements.push_back(parent.placement);
      m.idx_q.push_back(7 + k);
      m.idx_v.push_back(6 + k);
    }
    // Depth-first: every subtree must be a contiguous range of bodies.
    m.subtree_last.resize(m.nbodies);
    std::vector<int> subtree_size(m.nbodies, 1);
    for (int i = m.nbodies - 1; i > 0; --i) subtree_size[m.parents[i]] += subtree_size[i];
    for (int i = 0; i < m.nbodies; ++i) {
      m.subtree_last[i] = i + subtree_size[i] - 1;
      for (int d = i + 1; d <= m.subtree_last[i]; ++d) {
        BodyIndex a = d;
        while (a > i) a = m.parents[a];
        if (a != i) {
          fail(
              "{}: joint order is not depth-first: joint '{}' sits between the joints of the "
              "subtree of '{}'; list one leg (branch) after another",
              config_ ? yaml() : source_, m.joint_names[d], m.joint_names[i]);
        }
      }
    }
    m.dof_parents = {-1, 0, 1, 2, 3, 4};
    for (int i = 1; i < m.nbodies; ++i) {
      m.dof_parents.push_back(m.parents[i] == 0 ? 5 : m.idx_v[m.parents[i]]);
    }
    m.inertias.assign(m.nbodies, Inertia::Zero());
  }

  void set_axis(const Vec3& axis) {
    Model& m = model_;
    m.joint_axes.push_back(axis);
    for (int k = 0; k < 3; ++k) {
      for (const double sign : {1.0, -1.0}) {
        if ((axis - sign * Vec3::Unit(k)).norm() < 1e-12) {
          m.axis_kinds.push_back(static_cast<AxisKind>(k));
          m.axis_signs.push_back(sign);
          m.joint_axes.back() = sign * Vec3::Unit(k);
          return;
        }
      }
    }
    m.axis_kinds.push_back(AxisKind::General);
    m.axis_signs.push_back(1.0);
  }

  void add_inertias() {
    for (const auto& [name, place] : links_) {
      const urdf::LinkConstSharedPtr link = urdf_->getLink(name);
      if (!link || !link->inertial) continue;
      const urdf::Inertial& in = *link->inertial;
      Mat3 inertia;
      inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      detail::check_link_inertia(source_, name, in.mass, inertia);
      const SE3 origin = place.placement * to_se3(in.origin);
      model_.inertias[place.body] += origin.act(Inertia{in.mass, Vec3::Zero(), inertia});
    }
  }

  void add_frames() { add_link_frames(tree_.root); }

  void add_frame(const std::string& name, BodyIndex body, const SE3& placement, FrameType type) {
    // A joint frame coincides with its child link's frame; keep the first of equal names.
    if (model_.has_frame(name)) return;
    model_.frames.push_back({name, body, placement, type});
  }

  void add_link_frames(const std::string& link) {
    const LinkPlacement& here = links_.at(link);
    add_frame(link, here.body, here.placement, FrameType::Link);
    const auto it = tree_.child_joints.find(link);
    if (it == tree_.child_joints.end()) return;
    for (const auto& name : it->second) {
      const std::string& child = tree_.joints.at(name).child;
      const LinkPlacement& there = links_.at(child);
      add_frame(name, there.body, there.placement,
                is_movable(joint(name)) ? FrameType::Joint : FrameType::FixedJoint);
      add_link_frames(child);
    }
  }

  void set_limits() {
    Model& m = model_;
    m.lower_position_limit = VecX::Constant(m.nq, -kInf);
    m.upper_position_limit = VecX::Constant(m.nq, kInf);
    m.velocity_limit = VecX::Constant(m.nv, kInf);
    m.effort_limit = VecX::Constant(m.nv, kInf);
    m.armature = VecX::Zero(m.nv);
    for (int i = 1; i < m.nbodies; ++i) {
      const urdf::Joint& j = joint(m.joint_names[i]);
      const int iq = m.idx_q[i];
      const int iv = m.idx_v[i];
      if (j.limits) {
        if (m.joint_types[i] != JointType::Continuous) {
          m.lower_position_limit[iq] = j.limits->lower;
          m.upper_position_limit[iq] = j.limits->upper;
        }
        if (j.limits->velocity > 0.0) m.velocity_limit[iv] = j.limits->velocity;
        if (j.limits->effort > 0.0) m.effort_limit[iv] = j.limits->effort;
      }
    }
    if (config_ == nullptr) return;
    for (std::size_t l = 0; l < config_->legs.size(); ++l) {
      for (std::size_t k = 0; k < kJointsPerLeg; ++k) {
        const std::string& name = config_->legs[l].joints[k];
        const BodyIndex i = m.body_of_joint(name);
        const int iq = m.idx_q[i];
        const int iv = m.idx_v[i];
        const JointLimitConfig& y = config_->joint_limits[k];
        const char* kind = kLegJointNames[k];
        auto outside = [&](const char* field, double value, double urdf_value) {
          fail(
              "{}: joint_limits.{}.{} = {} lies outside the URDF limit of joint '{}' ({} = {}, "
              "{} line {})",
              yaml(), kind, field, value, name, field, urdf_value, source_, line(name));
        };
        if (y.lower < m.lower_position_limit[iq])
          outside("lower", y.lower, m.lower_position_limit[iq]);
        if (y.upper > m.upper_position_limit[iq])
          outside("upper", y.upper, m.upper_position_limit[iq]);
        if (y.velocity > m.velocity_limit[iv])
          outside("velocity", y.velocity, m.velocity_limit[iv]);
        if (y.effort > m.effort_limit[iv]) outside("effort", y.effort, m.effort_limit[iv]);
        m.lower_position_limit[iq] = y.lower;
        m.upper_position_limit[iq] = y.upper;
        m.velocity_limit[iv] = y.velocity;
        m.effort_limit[iv] = y.effort;
        m.armature[iv] = config_->armature[k];
      }
      if (!m.has_frame(config_->legs[l].foot_frame)) {
        fail("{}: legs[{}].foot_frame = '{}' is not a link or joint of {}", yaml(), l,
             config_->legs[l].foot_frame, source_);
      }
    }
  }

  // A movable joint must move some mass, or M has a zero row.
  void check_mass_distribution() const {
    const Model& m = model_;
    std::vector<double> subtree(m.nbodies, 0.0);
    for (int i = m.nbodies - 1; i >= 0; --i) {
      subtree[i] += m.inertias[i].mass;
      if (i > 0) subtree[m.parents[i]] += subtree[i];
    }
    for (int i = 1; i < m.nbodies; ++i) {
      if (!(subtree[i] > 0.0)) {
        fail("{}:{}: joint '{}' moves only massless links (its mass-matrix row would be zero)",
             source_, line(m.joint_names[i]), m.joint_names[i]);
      }
    }
    ensure(subtree[0] > 0.0, "{}: the robot has no mass (no link has an <inertial>)", source_);
  }

  std::string source_;
  const RobotConfig* config_;
  detail::UrdfStructure tree_;
  urdf::ModelInterfaceSharedPtr urdf_;
  std::vector<std::string> order_;
  std::map<std::string, LinkPlacement> links_;
  std::map<std::string, LinkPlacement> joint_parent_;  // movable joint -> parent body, placement
  Model model_;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  ensure(in.good(), "{}: cannot open URDF file", path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace

Model build_model_from_string(const std::string& urdf_xml, const std::string& source_name) {
  return ModelBuilder(urdf_xml, source_name, nullptr).build();
}

Model build_model_from_string(const std::string& urdf_xml, const std::string& source_name,
                              const RobotConfig& config) {
  return ModelBuilder(urdf_xml, source_name, &config).build();
}

Model build_model(const std::string& urdf_path) {
  return build_model_from_string(read_file(urdf_path), urdf_path);
}

Model build_model(const std::string& urdf_path, const RobotConfig& config) {
  return build_model_from_string(read_file(urdf_path), urdf_path, config);
}

Robot load_robot(const std::string& yaml_path) {
  Robot robot;
  robot.config = load_robot_config(yaml_path);
  robot.model = build_model(robot.config.urdf_path, robot.config);
  for (std::size_t l = 0; l < kNumLegs; ++l) {
    robot.foot_frames[l] = robot.model.frame_index(robot.config.legs[l].foot_frame);
  }
  return robot;
}

}  // namespace mato::model
