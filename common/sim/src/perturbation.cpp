// Drawing a perturbation instance from a seed, and applying it to the robot, the sim config and
// the motion's world.
#include "mato/sim/perturbation.hpp"

#include <cmath>
#include <random>

#include "mato/core/error.hpp"

namespace mato::sim {

namespace {

// mt19937_64's sequence is fixed by the standard; these conversions are this file's own, so an
// instance does not depend on the standard library's distributions.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(seed) {}
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double min, double max) { return min + (max - min) * unit(); }
  double symmetric(double half_width) { return uniform(-half_width, half_width); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace

Perturbation nominal_perturbation(const model::Model& model) {
  Perturbation p;
  const auto bodies = static_cast<std::size_t>(model.nbodies);
  const auto joints = static_cast<std::size_t>(model.num_joints());
  p.mass_scale.assign(bodies, 1.0);
  p.inertia_scale.assign(bodies, 1.0);
  p.com_offset.assign(bodies, Vec3::Zero());
  p.armature_scale.assign(joints, 1.0);
  return p;
}

Perturbation draw_perturbation(const PerturbationRanges& r, std::uint64_t seed,
                               const model::Model& model) {
  validate(r);
  Perturbation p = nominal_perturbation(model);
  p.seed = seed;
  Draw draw(seed);
  // A fixed order of draws: every knob takes its numbers whether its range is zero or not, so
  // widening one knob leaves the others' values alone.
  p.total_mass_scale = 1.0 + draw.symmetric(r.total_mass);
  double nominal = 0.0, scaled = 0.0;
  for (int i = 0; i < model.nbodies; ++i) {
    const auto k = static_cast<std::size_t>(i);
    p.mass_scale[k] = 1.0 + draw.symmetric(r.link_mass);
    p.inertia_scale[k] = 1.0 + draw.symmetric(r.link_inertia);
    for (int a = 0; a < 3; ++a) p.com_offset[k][a] = draw.symmetric(r.com_offset);
    nominal += model.inertias[k].mass;
    scaled += model.inertias[k].mass * p.mass_scale[k];
  }
  const double normalise = p.total_mass_scale * nominal / scaled;
  for (double& f : p.mass_scale) f *= normalise;
  p.friction_set = r.friction_set;
  const double friction = draw.uniform(r.friction.min, r.friction.max);
  if (r.friction_set) p.friction = friction;
  p.torque_limit_scale = draw.uniform(r.torque_limit.min, r.torque_limit.max);
  for (double& a : p.armature_scale) a = 1.0 + draw.symmetric(r.armature);
  p.ground_height = draw.symmetric(r.ground_height);
  const double impulse = draw.uniform(r.push_impulse.min, r.push_impulse.max);
  const double heading = draw.uniform(-M_PI, M_PI);
  p.push_impulse = Vec3(impulse * std::cos(heading), impulse * std::sin(heading), 0.0);
  p.push_time = draw.uniform(r.push_time.min, r.push_time.max);
  p.latency = draw.uniform(r.latency.min, r.latency.max);
  p.sensor_noise = r.sensor_noise;
  return p;
}

model::Robot perturbed_robot(const model::Robot& robot, const Perturbation& p) {
  model::Robot out = robot;
  model::Model& m = out.model;
  ensure(p.mass_scale.size() == static_cast<std::size_t>(m.nbodies) &&
             p.armature_scale.size() == static_cast<std::size_t>(m.num_joints()),
         "perturbation: drawn for {} bodies and {} joints, robot '{}' has {} and {}",
         p.mass_scale.size(), p.armature_scale.size(), m.name, m.nbodies, m.num_joints());
  for (int i = 0; i < m.nbodies; ++i) {
    const auto k = static_cast<std::size_t>(i);
    model::Inertia& y = m.inertias[k];
    y.mass *= p.mass_scale[k];
    y.lever += p.com_offset[k];
    y.rotational *= p.inertia_scale[k];
  }
  for (int j = 0; j < m.num_joints(); ++j)
    m.armature[6 + j] *= p.armature_scale[static_cast<std::size_t>(j)];
  m.effort_limit.tail(m.num_joints()) *= p.torque_limit_scale;
  for (auto& limit : out.config.joint_limits) {
    limit.effort *= p.torque_limit_scale;
    if (limit.torque_speed) limit.torque_speed->stall_torque *= p.torque_limit_scale;
  }
  return out;
}

void apply_perturbation(const Perturbation& p, SimConfig& config) {
  if (p.friction_set) config.contact.friction = p.friction;
  if (config.motors.torque_speed)
    for (double& stall : config.motors.torque_speed->stall_torque) stall *= p.torque_limit_scale;
}

motion::MotionSpec shifted_ground(const motion::MotionSpec& spec, double dz) {
  motion::MotionSpec out = spec;
  motion::Terrain& t = out.terrain;
  t.ground_height += dz;
  for (motion::TerrainBox& box : t.boxes) box.height += dz;
  for (motion::TerrainIncline& incline : t.inclines) incline.origin.z() += dz;
  if (out.initial.position) out.initial.position->z() += dz;
  if (out.initial.feet) out.initial.feet->row(2).array() += dz;
  return out;
}

}  // namespace mato::sim
