// Building the ODE world from the Model, the URDF's extras and the terrain.
#include <array>
#include <cmath>

#include "mato/model/configuration.hpp"
#include "mato/model/kinematics.hpp"
#include "mato/sim/ode_runtime.hpp"
#include "world_impl.hpp"

namespace mato::sim {

namespace {

void to_ode(const Mat3& r, dMatrix3 out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[4 * i + j] = r(i, j);
    out[4 * i + 3] = 0.0;
  }
}

// ODE's hinge stops act on its wrapped angle in (-pi, pi]; keep a margin so a stop is never
// crossed by wrapping around.
constexpr double kWrapMargin = 0.05;

}  // namespace

World::Impl::Impl(const model::Robot& robot, const motion::Terrain& terrain,
                  const SimConfig& sim_config)
    : model(robot.model), data(model), robot_config(robot.config), config(sim_config) {
  ensure_ode_initialized();
  validate(config);
  num_joints = model.num_joints();
  ensure(num_joints == kNumJoints,
         "sim: robot '{}' has {} joints, the simulator needs {} (4 legs x 3)", model.name,
         num_joints, kNumJoints);
  for (int i = 1; i < model.nbodies; ++i) {
    const model::JointType type = model.joint_types[i];
    ensure(type == model::JointType::Revolute || type == model::JointType::Continuous,
           "sim: joint '{}' of '{}' is not revolute; the simulator builds hinges only",
           model.joint_names[i], model.name);
  }
  geometry = read_robot_geometry(robot);
  drives = DriveLimits::from_config(config.motors, model.effort_limit.tail(num_joints));
  stop_soft =
      soft_constraint(config.joint_stops.stiffness, config.joint_stops.damping, config.time_step);
  contact_soft =
      soft_constraint(config.contact.stiffness, config.contact.damping, config.time_step);

  world = dWorldCreate();
  dWorldSetGravity(world, config.gravity.x(), config.gravity.y(), config.gravity.z());
  dWorldSetAutoDisableFlag(world, 0);
  dWorldSetCFM(world, config.joint_cfm);
  dWorldSetContactSurfaceLayer(world, 0.0);  // contacts are springs from zero penetration
  robot_space = dSimpleSpaceCreate(nullptr);
  terrain_space = dSimpleSpaceCreate(nullptr);
  contact_group = dJointGroupCreate(0);

  // Build in the neutral configuration: ODE's hinges measure angles from the relative pose
  // at construction, so building at q = 0 makes ODE's angle the Model's joint coordinate.
  model::forward_kinematics(model, data, model::neutral(model));
  build_bodies();
  build_joints();
  build_robot_geoms();
  build_terrain(terrain);

  command = JointCommand::zero(num_joints);
  joint_q = VecX::Zero(num_joints);
  joint_qd = VecX::Zero(num_joints);
  tau = VecX::Zero(num_joints);
  state.q = model::neutral(model);
  state.v = VecX::Zero(model.nv);
  state.tau = VecX::Zero(num_joints);
  set_state(state.q, state.v);
}

World::Impl::~Impl() {
  if (contact_group != nullptr) dJointGroupDestroy(contact_group);
  if (robot_space != nullptr) dSpaceDestroy(robot_space);  // destroys its geoms
  if (terrain_space != nullptr) dSpaceDestroy(terrain_space);
  if (world != nullptr) dWorldDestroy(world);  // destroys bodies and joints
}

void World::Impl::build_bodies() {
  for (int i = 0; i < model.nbodies; ++i) {
    const model::Inertia& y = model.inertias[i];
    ensure(y.mass > 0.0,
           "sim: body '{}' of '{}' has no mass (fixed-jointed links included); every moving "
           "body needs mass in ODE",
           model.body_names[i], model.name);
    dMass mass;
    dMassSetZero(&mass);
    const Mat3& I = y.rotational;
    dMassSetParameters(&mass, y.mass, 0.0, 0.0, 0.0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2),
                       I(1, 2));
    ensure(dMassCheck(&mass) != 0, "sim: ODE refuses the inertia of body '{}' of '{}'",
           model.body_names[i], model.name);
    dBodyID body = dBodyCreate(world);
    dBodySetMass(body, &mass);
    bodies.push_back(body);
    com_offset.push_back(y.lever);
    body_mass.push_back(y.mass);
    body_inertia.push_back(I);
    const model::SE3& pose = data.oMi[i];
    const Vec3 com = pose.act(y.lever);
    dBodySetPosition(body, com.x(), com.y(), com.z());
    dMatrix3 r;
    to_ode(pose.rotation, r);
    dBodySetRotation(body, r);
  }
}

void World::Impl::build_joints() {
  joints.resize(static_cast<std::size_t>(num_joints));
  for (int i = 1; i < model.nbodies; ++i) {
    const int j = model.idx_v[i] - 6;
    JointRuntime& joint = joints[static_cast<std::size_t>(j)];
    const JointPhysics& physics = geometry.joints[static_cast<std::size_t>(j)];
    joint.body = i;
    joint.iq = model.idx_q[i];
    joint.iv = model.idx_v[i];
    joint.armature = config.armature ? model.armature[joint.iv] : 0.0;
    joint.damping = config.joint_friction ? physics.damping : 0.0;
    joint.friction = config.joint_friction ? physics.friction : 0.0;
    joint.hard_lower = physics.hard_lower;
    joint.hard_upper = physics.hard_upper;

    // Body 1 = child, body 2 = parent: ODE's angle and rate are then child relative to parent
    // about the axis, the Model's joint coordinate.
    const model::SE3& pose = data.oMi[i];
    const Vec3 axis = pose.rotation * model.joint_axes[i];
    joint.hinge = dJointCreateHinge(world, nullptr);
    dJointAttach(joint.hinge, bodies[i], bodies[model.parents[i]]);
    dJointSetHingeAnchor(joint.hinge, pose.translation.x(), pose.translation.y(),
                         pose.translation.z());
    dJointSetHingeAxis(joint.hinge, axis.x(), axis.y(), axis.z());

    joint.ode_stops = std::isfinite(joint.hard_lower) && std::isfinite(joint.hard_upper) &&
                      joint.hard_lower > -M_PI + kWrapMargin &&
                      joint.hard_upper < M_PI - kWrapMargin;
    if (joint.ode_stops) {
      dJointSetHingeParam(joint.hinge, dParamHiStop, joint.hard_upper);
      dJointSetHingeParam(joint.hinge, dParamLoStop, joint.hard_lower);
      dJointSetHingeParam(joint.hinge, dParamStopERP, stop_soft.erp);
      dJointSetHingeParam(joint.hinge, dParamStopCFM, stop_soft.cfm);
      dJointSetHingeParam(joint.hinge, dParamBounce, 0.0);
    }
    dJointSetHingeParam(joint.hinge, dParamFMax, 0.0);  // armature row: enabled per step

    if (joint.friction > 0.0) {
      // Coulomb friction: a velocity-zero motor whose force saturates at the friction torque.
      joint.friction_motor = dJointCreateAMotor(world, nullptr);
      dJointAttach(joint.friction_motor, bodies[i], bodies[model.parents[i]]);
      dJointSetAMotorMode(joint.friction_motor, dAMotorUser);
      dJointSetAMotorNumAxes(joint.friction_motor, 1);
      dJointSetAMotorAxis(joint.friction_motor, 0, 1, axis.x(), axis.y(), axis.z());
      dJointSetAMotorParam(joint.friction_motor, dParamVel, 0.0);
      dJointSetAMotorParam(joint.friction_motor, dParamFMax, joint.friction);
    }
  }
  if (config.fixed_base) {
    base_weld = dJointCreateFixed(world, nullptr);
    dJointAttach(base_weld, bodies[0], nullptr);
    dJointSetFixed(base_weld);
  }
}

void World::Impl::build_robot_geoms() {
  for (const CollisionShape& shape : geometry.shapes) {
    dGeomID geom = nullptr;
    switch (shape.kind) {
      case ShapeKind::Sphere: geom = dCreateSphere(robot_space, shape.size.x()); break;
      case ShapeKind::Box:
        geom = dCreateBox(robot_space, shape.size.x(), shape.size.y(), shape.size.z());
        break;
      case ShapeKind::Cylinder:
        geom = dCreateCylinder(robot_space, shape.size.x(), shape.size.y());
        break;
    }
    dGeomSetBody(geom, bodies[shape.body]);
    const Vec3 offset = shape.placement.translation - com_offset[shape.body];
    dGeomSetOffsetPosition(geom, offset.x(), offset.y(), offset.z());
    dMatrix3 r;
    to_ode(shape.placement.rotation, r);
    dGeomSetOffsetRotation(geom, r);
    robot_geoms.push_back(geom);
    geom_foot.push_back(shape.foot);
  }
}

void World::Impl::build_terrain(const motion::Terrain& terrain) {
  const TerrainSolids solids = terrain_solids(terrain, config.terrain.depth, config.terrain.extent);
  if (solids.half_space)
    terrain_geoms.push_back(dCreatePlane(terrain_space, 0.0, 0.0, 1.0, *solids.half_space));
  for (const SolidBox& box : solids.boxes) {
    dGeomID geom = dCreateBox(terrain_space, 2.0 * box.half_extents.x(), 2.0 * box.half_extents.y(),
                              2.0 * box.half_extents.z());
    dGeomSetPosition(geom, box.center.x(), box.center.y(), box.center.z());
    terrain_geoms.push_back(geom);
  }
  convex_data.reserve(solids.prisms.size());  // the geoms keep pointers into these
  for (const SolidPrism& prism : solids.prisms) {
    ConvexData& c = convex_data.emplace_back();
    // ODE wants the hull around its geom origin: put the origin at the corners' centroid.
    std::array<Vec3, 8> corners;
    for (std::size_t k = 0; k < 4; ++k) {
      corners[k] = prism.top[k];
      corners[k + 4] = Vec3(prism.top[k].x(), prism.top[k].y(), prism.bottom);
    }
    Vec3 centroid = Vec3::Zero();
    for (const Vec3& p : corners) centroid += p / 8.0;
    for (const Vec3& p : corners) {
      const Vec3 local = p - centroid;
      c.points.insert(c.points.end(), {local.x(), local.y(), local.z()});
    }
    // Faces (outward normal n, plane n.x = d in local coordinates) and their corners
    // counter-clockwise seen from outside; top corners 0-3, bottom corners 4-7 below them.
    const std::array<Vec3, 6> normals{prism.normal,  Vec3(0, 0, -1), Vec3(0, -1, 0),
                                      Vec3(1, 0, 0), Vec3(0, 1, 0),  Vec3(-1, 0, 0)};
    const std::array<std::size_t, 6> on_face{0, 4, 0, 1, 2, 3};  // a corner of each face
    for (std::size_t f = 0; f < normals.size(); ++f) {
      const Vec3& n = normals[f];
      c.planes.insert(c.planes.end(), {n.x(), n.y(), n.z(), n.dot(corners[on_face[f]] - centroid)});
    }
    c.polygons = {4, 0, 1, 2, 3,   // top
                  4, 4, 7, 6, 5,   // bottom
                  4, 4, 5, 1, 0,   // y = y_min
                  4, 5, 6, 2, 1,   // x = x_max
                  4, 6, 7, 3, 2,   // y = y_max
                  4, 7, 4, 0, 3};  // x = x_min
    dGeomID geom =
        dCreateConvex(terrain_space, c.planes.data(), 6, c.points.data(), 8, c.polygons.data());
    dGeomSetPosition(geom, centroid.x(), centroid.y(), centroid.z());
    terrain_geoms.push_back(geom);
  }
  const std::size_t max_points = static_cast<std::size_t>(config.contact.max_points);
  contact_points.resize(max_points);
  const std::size_t capacity =
      robot_geoms.size() * max_points * std::max<std::size_t>(1, terrain_geoms.size());
  feedback.resize(capacity);
  feedback_owner.resize(capacity, -1);
}

}  // namespace mato::sim
