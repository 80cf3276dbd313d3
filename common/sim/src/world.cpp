#include "mato/sim/world.hpp"

#include "world_impl.hpp"

namespace mato::sim {

World::World(const model::Robot& robot, const motion::Terrain& terrain, const SimConfig& config)
    : impl_(std::make_unique<Impl>(robot, terrain, config)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::set_state(const VecX& q, const VecX& v) { impl_->set_state(q, v); }

void World::reset_clock() {
  impl_->steps = 0;
  impl_->state.step = 0;
  impl_->state.time = 0.0;
}

void World::set_command(const JointCommand& command) {
  const int n = impl_->num_joints;
  ensure(command.q_des.size() == n && command.qd_des.size() == n && command.kp.size() == n &&
             command.kd.size() == n && command.tau_ff.size() == n,
         "sim: a joint command needs {} entries in every field", n);
  impl_->command = command;
}

void World::set_motor_mode(MotorMode mode) { impl_->mode = mode; }

void World::set_gravity(const Vec3& gravity) {
  ensure(gravity.allFinite(), "sim: gravity must be finite, got ({}, {}, {})", gravity.x(),
         gravity.y(), gravity.z());
  impl_->config.gravity = gravity;
  dWorldSetGravity(impl_->world, gravity.x(), gravity.y(), gravity.z());
}
const Vec3& World::gravity() const { return impl_->config.gravity; }
MotorMode World::motor_mode() const { return impl_->mode; }
const JointCommand& World::command() const { return impl_->command; }

void World::add_base_impulse(const Vec3& impulse) {
  ensure(impulse.allFinite(), "sim: a base impulse must be finite, got ({}, {}, {})", impulse.x(),
         impulse.y(), impulse.z());
  impl_->pending_impulse += impulse;
}

void World::step() { impl_->step(); }
void World::step(int count) {
  for (int k = 0; k < count; ++k) impl_->step();
}

const SimState& World::state() const { return impl_->state; }
double World::time() const { return impl_->state.time; }
double World::time_step() const { return impl_->config.time_step; }
const model::Model& World::model() const { return impl_->model; }
const SimConfig& World::config() const { return impl_->config; }
const RobotGeometry& World::geometry() const { return impl_->geometry; }
const DriveLimits& World::drive_limits() const { return impl_->drives; }
int World::contact_count() const { return impl_->contacts_used; }

namespace {

Vec3 position_of(dBodyID body) {
  const dReal* p = dBodyGetPosition(body);
  return Vec3(p[0], p[1], p[2]);
}
Vec3 linear_velocity_of(dBodyID body) {
  const dReal* p = dBodyGetLinearVel(body);
  return Vec3(p[0], p[1], p[2]);
}
Vec3 angular_velocity_of(dBodyID body) {
  const dReal* p = dBodyGetAngularVel(body);
  return Vec3(p[0], p[1], p[2]);
}
Mat3 world_inertia(dBodyID body, const Mat3& local) {
  const dReal* r = dBodyGetRotation(body);
  Mat3 rotation;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rotation(i, j) = r[4 * i + j];
  return rotation * local * rotation.transpose();
}

}  // namespace

Vec3 World::center_of_mass() const {
  Vec3 moment = Vec3::Zero();
  double mass = 0.0;
  for (std::size_t i = 0; i < impl_->bodies.size(); ++i) {
    moment += impl_->body_mass[i] * position_of(impl_->bodies[i]);
    mass += impl_->body_mass[i];
  }
  return moment / mass;
}

Vec6 World::centroidal_momentum() const {
  const Vec3 com = center_of_mass();
  Vec3 linear = Vec3::Zero();
  Vec3 angular = Vec3::Zero();
  for (std::size_t i = 0; i < impl_->bodies.size(); ++i) {
    const dBodyID body = impl_->bodies[i];
    const Vec3 p = impl_->body_mass[i] * linear_velocity_of(body);
    linear += p;
    angular += world_inertia(body, impl_->body_inertia[i]) * angular_velocity_of(body) +
               (position_of(body) - com).cross(p);
  }
  Vec6 h;
  h << linear, angular;
  return h;
}

double World::kinetic_energy() const {
  double energy = 0.0;
  for (std::size_t i = 0; i < impl_->bodies.size(); ++i) {
    const dBodyID body = impl_->bodies[i];
    const Vec3 v = linear_velocity_of(body);
    const Vec3 w = angular_velocity_of(body);
    energy += 0.5 * impl_->body_mass[i] * v.squaredNorm() +
              0.5 * w.dot(world_inertia(body, impl_->body_inertia[i]) * w);
  }
  for (int j = 0; j < impl_->num_joints; ++j) {
    const double qd = impl_->joint_qd[j];
    energy += 0.5 * impl_->joints[static_cast<std::size_t>(j)].armature * qd * qd;
  }
  return energy;
}

double World::potential_energy() const {
  double energy = 0.0;
  for (std::size_t i = 0; i < impl_->bodies.size(); ++i)
    energy -= impl_->body_mass[i] * impl_->config.gravity.dot(position_of(impl_->bodies[i]));
  return energy;
}

}  // namespace mato::sim
