#include "mato/sim/disturbances.hpp"

#include <cmath>

#include "mato/core/error.hpp"

namespace mato::sim {

namespace {
// Keeps the sensor noise's sequence apart from anything else drawn from the same seed.
constexpr std::uint64_t kSensorStream = 0x5e5505e5505e55ULL;
}  // namespace

Disturbances::Disturbances(const Perturbation& perturbation, const model::RobotConfig& robot,
                           double time_step, double sample_period)
    : perturbation_(perturbation),
      noise_(robot, perturbation.sensor_noise, sample_period, perturbation.seed ^ kSensorStream) {
  ensure(std::isfinite(time_step) && time_step > 0.0,
         "disturbances: time step must be > 0 s, got {}", time_step);
  ensure(std::isfinite(perturbation.latency) && perturbation.latency >= 0.0,
         "disturbances: latency must be >= 0 s, got {}", perturbation.latency);
  latency_steps_ = static_cast<int>(std::lround(perturbation.latency / time_step));
  line_.resize(static_cast<std::size_t>(latency_steps_) + 1);
}

const JointCommand& Disturbances::before_step(World& world, const JointCommand& command) {
  if (!pushed_ && world.time() >= perturbation_.push_time - 1e-12) {
    pushed_ = true;
    if (!perturbation_.push_impulse.isZero()) world.add_base_impulse(perturbation_.push_impulse);
  }
  if (latency_steps_ == 0) return command;
  // line_[head_] receives this step's command; the oldest slot is head_ + 1 (mod size).
  line_[head_] = command;
  ++filled_;
  const std::size_t size = line_.size();
  const std::size_t out =
      filled_ >= size ? (head_ + 1) % size : 0;  // before it fills: the first command
  head_ = (head_ + 1) % size;
  return line_[out];
}

const SimState& Disturbances::measured(const SimState& truth) { return noise_.measure(truth); }

void Disturbances::reset() {
  pushed_ = false;
  head_ = 0;
  filled_ = 0;
}

}  // namespace mato::sim
