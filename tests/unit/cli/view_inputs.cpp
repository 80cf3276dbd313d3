#include "view_inputs.hpp"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "cli_runner.hpp"

namespace mato::test {

ViewInputs make_view_inputs(const std::string& stem, int domain_id) {
  namespace fs = std::filesystem;
  ViewInputs in;
  in.dir = (fs::temp_directory_path() / (stem + "." + std::to_string(::getpid()))).string();
  fs::remove_all(in.dir);
  fs::create_directories(in.dir);
  in.plan = in.dir + "/plan.json";
  in.sim_log = in.dir + "/drop.csv";
  const CliResult plan =
      run_mato("plan --local --motion twisting_jump --iterations 1 --out " + in.plan);
  if (plan.status != 0) throw std::runtime_error("mato plan failed: " + plan.err);
  const std::string env = "env CYCLONEDDS_URI=file://" + std::string(MATO_DEPLOY_DIR) +
                          "/dds/loopback.xml MATO_DOMAIN_ID=" + std::to_string(domain_id) +
                          " STATE_DIRECTORY=" + in.dir + " ";  // its e-stop latch file
  const CliResult sim =
      run_executable(env + "timeout 30 " + MATO_SIM_EXE,
                     "--motion " + std::string(MATO_DEPLOY_DIR) +
                         "/motions/twisting_jump.yaml --clock realtime --spawn air "
                         "--drop-height 0.1 --duration 0.6 --log " +
                         in.sim_log);
  if (sim.status != 0) throw std::runtime_error("mato-sim failed: " + sim.err);
  return in;
}

}  // namespace mato::test
