// Setting the state, one physics step, and reading the state back out of ODE.
#include <cmath>

#include "mato/model/configuration.hpp"
#include "mato/model/kinematics.hpp"
#include "mato/sim/ode_runtime.hpp"
#include "world_impl.hpp"

namespace mato::sim {

namespace {

Vec3 vec3(const dReal* p) { return Vec3(p[0], p[1], p[2]); }

Mat3 rotation_of(dBodyID body) {
  const dReal* r = dBodyGetRotation(body);
  Mat3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = r[4 * i + j];
  return out;
}

Quat quaternion_of(dBodyID body) {
  const dReal* q = dBodyGetQuaternion(body);  // w x y z
  return Quat(q[0], q[1], q[2], q[3]);
}

void near_callback(void* data, dGeomID a, dGeomID b) {
  auto* impl = static_cast<World::Impl*>(data);
  if (dGeomIsSpace(a) || dGeomIsSpace(b)) {
    dSpaceCollide2(a, b, data, &near_callback);
    return;
  }
  const bool a_robot = dGeomGetBody(a) != nullptr;
  const bool b_robot = dGeomGetBody(b) != nullptr;
  if (a_robot == b_robot) return;  // terrain-terrain never moves; robot self-collision is off
  if (a_robot) {
    impl->collide_pair(a, b);
  } else {
    impl->collide_pair(b, a);
  }
}

}  // namespace

double World::Impl::hinge_angle(const JointRuntime& joint) const {
  return dJointGetHingeAngle(joint.hinge);
}

void World::Impl::set_state(const VecX& q_in, const VecX& v) {
  model::check_sizes(model, "q", q_in.size(), model.nq);
  model::check_sizes(model, "v", v.size(), model.nv);
  ensure(q_in.allFinite() && v.allFinite(), "sim: set_state needs finite q and v");
  VecX q = q_in;
  q.segment<4>(3) = model::base_quaternion(model, q).coeffs();  // tolerance check + normalise
  model::forward_kinematics(model, data, q, v);
  for (int i = 0; i < model.nbodies; ++i) {
    const model::SE3& pose = data.oMi[i];
    const model::Motion& twist = data.v[i];  // body frame
    const Vec3 com = pose.act(com_offset[i]);
    const Vec3 omega = pose.rotation * twist.angular;
    const Vec3 v_com = pose.rotation * (twist.linear + twist.angular.cross(com_offset[i]));
    const Quat r(pose.rotation);
    const dQuaternion quaternion{r.w(), r.x(), r.y(), r.z()};
    dBodyID body = bodies[i];
    dBodySetPosition(body, com.x(), com.y(), com.z());
    dBodySetQuaternion(body, quaternion);
    dBodySetLinearVel(body, v_com.x(), v_com.y(), v_com.z());
    dBodySetAngularVel(body, omega.x(), omega.y(), omega.z());
    dBodySetForce(body, 0.0, 0.0, 0.0);
    dBodySetTorque(body, 0.0, 0.0, 0.0);
  }
  for (JointRuntime& joint : joints) joint.angle = q[joint.iq];
  if (base_weld != nullptr) dJointSetFixed(base_weld);
  dJointGroupEmpty(contact_group);
  contacts_used = 0;
  tau.setZero();
  pending_impulse.setZero();
  read_state(false);
}

void World::Impl::step() {
  ensure_ode_initialized();  // this thread's ODE collision data
  apply_drives();
  prepare_joint_rows();
  collide();
  if (!pending_impulse.isZero()) {
    const Vec3 force = pending_impulse / config.time_step;
    dBodyAddForce(bodies[0], force.x(), force.y(), force.z());
    pending_impulse.setZero();
  }
  dWorldStep(world, config.time_step);
  ++steps;
  read_state(true);
  dJointGroupEmpty(contact_group);
}

void World::Impl::apply_drives() {
  drive_torques(drives, mode, command, joint_q, joint_qd, tau);
  for (int j = 0; j < num_joints; ++j) {
    JointRuntime& joint = joints[static_cast<std::size_t>(j)];
    double torque = tau[j];
    if (!joint.ode_stops) {
      // Penalty stops on the unwrapped angle: a spring-damper that only ever pushes back.
      const double q = joint_q[j];
      const double qd = joint_qd[j];
      const double kp = config.joint_stops.stiffness;
      const double kd = config.joint_stops.damping;
      if (q < joint.hard_lower) torque += std::max(0.0, kp * (joint.hard_lower - q) - kd * qd);
      if (q > joint.hard_upper) torque += std::min(0.0, kp * (joint.hard_upper - q) - kd * qd);
    }
    dJointAddHingeTorque(joint.hinge, torque);
  }
}

void World::Impl::prepare_joint_rows() {
  // The hinge's motor row carries the armature a and the viscous damping b implicitly:
  //   J v+ = vel - cfm lambda  with  1/cfm = a/h + b,  vel = a qd / (a + b h)
  // gives lambda = -a (qd+ - qd) / h - b qd+, i.e. (M + diag(a)) dv/dt = tau - h - b qd+.
  const double h = config.time_step;
  for (int j = 0; j < num_joints; ++j) {
    JointRuntime& joint = joints[static_cast<std::size_t>(j)];
    const double a = joint.armature;
    const double b = joint.damping;
    bool active = a + b * h > 0.0;
    if (active && joint.ode_stops) {
      // At a stop ODE turns the motor row into the stop's row and applies +-FMax as a torque
      // instead; the row is left off while the stop is engaged (armature ignored there).
      const double angle = hinge_angle(joint);
      active = angle > joint.hard_lower && angle < joint.hard_upper;
    }
    if (!active) {
      dJointSetHingeParam(joint.hinge, dParamFMax, 0.0);
      continue;
    }
    dJointSetHingeParam(joint.hinge, dParamCFM, 1.0 / (a / h + b));
    dJointSetHingeParam(joint.hinge, dParamVel, a * joint_qd[j] / (a + b * h));
    dJointSetHingeParam(joint.hinge, dParamFMax, dInfinity);
  }
}

void World::Impl::collide() {
  dJointGroupEmpty(contact_group);
  contacts_used = 0;
  dSpaceCollide2(reinterpret_cast<dGeomID>(robot_space), reinterpret_cast<dGeomID>(terrain_space),
                 this, &near_callback);
}

void World::Impl::collide_pair(dGeomID robot_geom, dGeomID terrain_geom) {
  const int count = dCollide(robot_geom, terrain_geom, static_cast<int>(contact_points.size()),
                             contact_points.data(), sizeof(dContactGeom));
  if (count <= 0) return;
  int owner = -1;
  for (std::size_t g = 0; g < robot_geoms.size(); ++g)
    if (robot_geoms[g] == robot_geom) owner = geom_foot[g];
  dBodyID body = dGeomGetBody(robot_geom);
  for (int k = 0; k < count; ++k) {
    if (contacts_used >= static_cast<int>(feedback.size())) return;  // capacity covers every pair
    dContact contact{};
    contact.geom = contact_points[static_cast<std::size_t>(k)];
    contact.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    contact.surface.mu = config.contact.friction;
    contact.surface.soft_erp = contact_soft.erp;
    contact.surface.soft_cfm = contact_soft.cfm;
    dJointID joint = dJointCreateContact(world, contact_group, &contact);
    dJointAttach(joint, body, nullptr);
    const std::size_t slot = static_cast<std::size_t>(contacts_used++);
    feedback[slot] = dJointFeedback{};
    feedback_owner[slot] = owner;
    dJointSetFeedback(joint, &feedback[slot]);
  }
}

void World::Impl::read_state(bool after_step) {
  const dBodyID base = bodies[0];
  const Mat3 r = rotation_of(base);
  const Quat orientation = quaternion_of(base).normalized();
  const Vec3 omega = vec3(dBodyGetAngularVel(base));
  const Vec3 lever = r * com_offset[0];
  const Vec3 p = vec3(dBodyGetPosition(base)) - lever;
  const Vec3 v_origin = vec3(dBodyGetLinearVel(base)) - omega.cross(lever);

  state.q.head<3>() = p;
  state.q.segment<4>(3) = orientation.coeffs();  // x y z w
  state.v.head<3>() = v_origin;
  state.v.segment<3>(3) = omega;
  for (int j = 0; j < num_joints; ++j) {
    JointRuntime& joint = joints[static_cast<std::size_t>(j)];
    const double raw = hinge_angle(joint);
    joint.angle += std::remainder(raw - joint.angle, 2.0 * M_PI);
    joint_q[j] = joint.angle;
    joint_qd[j] = dJointGetHingeAngleRate(joint.hinge);
    state.q[joint.iq] = joint_q[j];
    state.v[joint.iv] = joint_qd[j];
  }

  state.step = steps;
  state.time = static_cast<double>(steps) * config.time_step;
  state.tau = tau;
  state.motor_mode = mode;
  state.foot_contact.fill(false);
  state.foot_force.setZero();
  state.body_contact = false;
  for (int k = 0; k < contacts_used; ++k) {
    const int owner = feedback_owner[static_cast<std::size_t>(k)];
    const Vec3 force = vec3(feedback[static_cast<std::size_t>(k)].f1);
    if (owner >= 0) {
      state.foot_contact[static_cast<std::size_t>(owner)] = true;
      state.foot_force.col(owner) += force;
    } else {
      state.body_contact = true;
    }
  }

  const Vec3 acceleration =
      after_step ? Vec3((v_origin - previous_base_velocity) / config.time_step) : Vec3::Zero();
  previous_base_velocity = v_origin;
  state.imu.orientation = orientation;
  state.imu.angular_velocity = r.transpose() * omega;
  state.imu.linear_acceleration = r.transpose() * (acceleration - config.gravity);
}

}  // namespace mato::sim
