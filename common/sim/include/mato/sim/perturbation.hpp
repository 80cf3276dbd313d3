#pragma once
// Model error for Monte Carlo flights: a set of ranges (deploy/perturbations/*.yaml) and one
// instance drawn from it by a seed. The same seed and ranges always give the same instance
// (mt19937_64, whose output the C++ standard fixes, turned into numbers by this file's own
// formulas rather than std's implementation-defined distributions).
//
//   const PerturbationRanges ranges =
//   load_perturbation_ranges("deploy/perturbations/nominal.yaml"); const Perturbation p =
//   draw_perturbation(ranges, seed, robot.model); const model::Robot truth = perturbed_robot(robot,
//   p);     // the ODE world's robot apply_perturbation(p, config);                            //
//   friction, motor line const motion::MotionSpec world_spec = shifted_ground(spec,
//   p.ground_height);
//
// What changes (every knob absent from the file stays nominal):
//   link masses   m_i' = m_i f_i F M / sum_k(m_k f_k), f_i ~ U[1 - link_mass, 1 + link_mass],
//                 F ~ U[1 - total_mass, 1 + total_mass]: the total is exactly F M, each link
//                 about f_i F of its own
//   inertias      rotational inertia about the CoM x g_i ~ U[1 - link_inertia, 1 + link_inertia]
//   CoM offsets   each link's centre of mass moved by U[-com_offset, com_offset] per axis (m)
//   friction      the contact's Coulomb coefficient U[friction.min, friction.max] (absolute)
//   torque limit  every joint's effort limit (and torque-speed line) x U[torque_limit.min, max]
//   armature      each joint's reflected rotor inertia x U[1 - armature, 1 + armature]
//   ground        terrain, spawn pose and footholds raised by U[-ground_height, ground_height] (m)
//   push          a horizontal impulse of U[push.impulse] N s in a uniform direction on the trunk
//                 at sim time U[push.time] s (disturbances.hpp applies it)
//   latency       commands reach the drives U[latency] s late (whole physics steps)
//   sensor noise  x sensor_noise of the robot YAML's datasheet levels (0: none)
#include <cstdint>
#include <string>
#include <vector>

#include "mato/core/types.hpp"
#include "mato/core/yaml.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/sim/sim_config.hpp"

namespace mato::sim {

struct UniformRange {
  double min = 0.0, max = 0.0;
  bool operator==(const UniformRange&) const = default;
};

// Relative knobs are half-widths (0.1 = +-10 %); a zero width or an absent knob is nominal.
struct PerturbationRanges {
  double total_mass = 0.0;              // relative
  double link_mass = 0.0;               // relative
  double link_inertia = 0.0;            // relative
  double com_offset = 0.0;              // m, per axis
  bool friction_set = false;            // false: the configured (plan's) friction
  UniformRange friction{};              // absolute coefficient
  UniformRange torque_limit{1.0, 1.0};  // factor on the effort limits
  double armature = 0.0;                // relative
  double ground_height = 0.0;           // m
  UniformRange push_impulse{};          // N s, horizontal
  UniformRange push_time{};             // s of sim time since the last reset
  UniformRange latency{};               // s
  double sensor_noise = 0.0;            // factor on the robot YAML's `sensors` levels
};

// One instance. Per-body vectors are in the Model's body order (0 = trunk), per-joint in q order.
struct Perturbation {
  std::uint64_t seed = 0;
  double total_mass_scale = 1.0;
  std::vector<double> mass_scale;     // m_i' / m_i
  std::vector<double> inertia_scale;  // on the rotational inertia about the CoM
  std::vector<Vec3> com_offset;       // m, in the link frame
  bool friction_set = false;
  double friction = 0.0;  // drawn; without friction_set, whatever the caller records
  double torque_limit_scale = 1.0;
  std::vector<double> armature_scale;
  double ground_height = 0.0;        // m
  Vec3 push_impulse = Vec3::Zero();  // N s, world
  double push_time = 0.0;            // s; no push when the impulse is zero
  double latency = 0.0;              // s
  double sensor_noise = 0.0;
};

// Throws mato::Error naming the field for a negative width, min > max, a friction below 0, a
// torque factor outside (0, 1.5], widths that could make a mass or inertia non-positive.
void validate(const PerturbationRanges& ranges);
// Keys: total_mass, link_mass, link_inertia, com_offset, armature, ground_height, sensor_noise
// (numbers), friction, torque_limit, latency ({min, max}), push ({impulse: {min, max}, time:
// {min, max}}). Unknown keys are errors.
PerturbationRanges parse_perturbation_ranges(const YamlNode& node);
PerturbationRanges load_perturbation_ranges(const std::string& path);

Perturbation draw_perturbation(const PerturbationRanges& ranges, std::uint64_t seed,
                               const model::Model& model);
// The nominal instance (everything at scale 1, offsets 0) for `model`.
Perturbation nominal_perturbation(const model::Model& model);

// The robot the simulator builds: masses, inertias, CoM, armature, effort limits changed.
// The kinematics (and so the plan's geometry) stay the robot's.
model::Robot perturbed_robot(const model::Robot& robot, const Perturbation& p);
// Friction (if drawn) and the torque-speed line's stall torque into the sim config.
void apply_perturbation(const Perturbation& p, SimConfig& config);
// The spec with its terrain, initial base position and initial footholds raised by dz.
motion::MotionSpec shifted_ground(const motion::MotionSpec& spec, double dz);

// One line of JSON naming every value (what mato-sim logs and records).
std::string to_json(const Perturbation& p);

}  // namespace mato::sim
