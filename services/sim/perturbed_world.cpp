#include "perturbed_world.hpp"

#include <spdlog/spdlog.h>

#include <fstream>

#include "mato/core/error.hpp"

namespace mato::sim_service {

WorldInputs world_inputs(const ServiceConfig& config, const model::Robot& robot,
                         const motion::MotionSpec& spec) {
  WorldInputs in{robot, spec, config, std::nullopt};
  if (config.perturbation_ranges.empty()) return in;
  const sim::PerturbationRanges ranges = sim::load_perturbation_ranges(config.perturbation_ranges);
  const sim::Perturbation p = sim::draw_perturbation(ranges, config.perturbation_seed, robot.model);
  in.robot = sim::perturbed_robot(robot, p);
  in.spec = sim::shifted_ground(spec, p.ground_height);
  sim::apply_perturbation(p, in.config.sim);
  in.perturbation = p;
  in.perturbation->friction = in.config.sim.contact.friction;  // the one in force, drawn or not
  const std::string json = sim::to_json(*in.perturbation);
  spdlog::info("mato-sim: perturbation from {} (seed {}): {}", config.perturbation_ranges, p.seed,
               json);
  if (!config.perturbation_record.empty()) {
    std::ofstream out(config.perturbation_record);
    out << json << '\n';
    ensure(out.good(), "mato-sim: cannot write the perturbation record {}",
           config.perturbation_record);
  }
  return in;
}

}  // namespace mato::sim_service
