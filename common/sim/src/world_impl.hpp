#pragma once
// Internal: the state of a World. Only the sim sources include ODE.
#include <ode/ode.h>

#include <vector>

#include "mato/model/data.hpp"
#include "mato/sim/soft_constraint.hpp"
#include "mato/sim/terrain_solids.hpp"
#include "mato/sim/world.hpp"

namespace mato::sim {

// Per joint, in the model's joint order.
struct JointRuntime {
  model::BodyIndex body = 0;  // child body (Model index)
  int iq = 0;                 // index in q
  int iv = 0;                 // index in v
  double armature = 0.0;      // kg m^2, reflected rotor inertia (0 if disabled)
  double damping = 0.0;       // N m s/rad (0 if joint friction is disabled)
  double friction = 0.0;      // N m
  double hard_lower = 0.0;    // rad
  double hard_upper = 0.0;
  bool ode_stops =
      false;           // stops as ODE hinge limits (range inside (-pi, pi)), else penalty torques
  double angle = 0.0;  // unwrapped joint angle (ODE's hinge angle lives in (-pi, pi])
  dJointID hinge = nullptr;
  dJointID friction_motor = nullptr;
};

// The persistent arrays of one convex terrain prism (dCreateConvex does not copy them).
struct ConvexData {
  std::vector<dReal> planes;
  std::vector<dReal> points;
  std::vector<unsigned int> polygons;
};

struct World::Impl {
  Impl(const model::Robot& robot, const motion::Terrain& terrain, const SimConfig& config);
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void build_bodies();
  void build_joints();
  void build_robot_geoms();
  void build_terrain(const motion::Terrain& terrain);

  void set_state(const VecX& q, const VecX& v);
  void step();
  void apply_drives();
  void prepare_joint_rows();
  void collide();
  void collide_pair(dGeomID robot_geom, dGeomID terrain_geom);
  void read_state(bool after_step);

  double hinge_angle(const JointRuntime& joint) const;

  model::Model model;
  model::Data data;
  model::RobotConfig robot_config;
  SimConfig config;
  RobotGeometry geometry;
  DriveLimits drives;
  int num_joints = 0;
  SoftConstraint stop_soft;
  SoftConstraint contact_soft;

  dWorldID world = nullptr;
  dSpaceID robot_space = nullptr;
  dSpaceID terrain_space = nullptr;
  dJointGroupID contact_group = nullptr;
  std::vector<dBodyID> bodies;   // per Model body, at its centre of mass with the link's axes
  std::vector<Vec3> com_offset;  // centre of mass in the link frame
  std::vector<double> body_mass;
  std::vector<Mat3> body_inertia;  // about the centre of mass, link axes
  std::vector<JointRuntime> joints;
  dJointID base_weld = nullptr;

  std::vector<dGeomID> robot_geoms;
  std::vector<int> geom_foot;  // leg index per robot geom, -1 for other shapes
  std::vector<dGeomID> terrain_geoms;
  std::vector<ConvexData> convex_data;

  std::vector<dContactGeom> contact_points;  // dCollide scratch, config.contact.max_points
  std::vector<dJointFeedback> feedback;      // fixed capacity: one per possible contact joint
  std::vector<int> feedback_owner;           // leg index, -1 for other shapes
  int contacts_used = 0;

  JointCommand command;
  MotorMode mode = MotorMode::Off;
  VecX joint_q, joint_qd, tau;
  SimState state;
  Vec3 previous_base_velocity = Vec3::Zero();
  Vec3 pending_impulse = Vec3::Zero();  // N s on the trunk, delivered by the next step
  std::uint64_t steps = 0;
};

}  // namespace mato::sim
