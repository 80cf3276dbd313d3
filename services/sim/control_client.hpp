#pragma once
// `mato-sim control ...` and `mato-sim status`: the operator's side of mato/sim_control and
// mato/sim_status from a shell, for a simulator running elsewhere on the same DDS domain.
//   mato-sim control reset [--spawn standing|air] [--drop-height m]
//   mato-sim control pause | resume | step --steps N | gravity --gravity x y z
//   mato-sim status
// Each request waits for the SimStatus that answers it and prints one line: exit 0 if carried
// out, 1 if refused (the reason printed), 2 if no simulator answered within the timeout.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "mato/dds/domain.hpp"
#include "mato/dds/messages.hpp"

namespace mato::sim_service {

struct ControlClientOptions {
  std::string request;               // reset, pause, resume, step, gravity
  std::uint32_t steps = 1;           // step
  std::string spawn = "configured";  // reset: configured, standing, air
  double drop_height = 0.0;          // reset with air; 0 = the simulator's configured height
  std::vector<double> gravity;       // gravity: 3 numbers
  double timeout = 10.0;             // s to find the simulator and get the answer
};

int run_control_client(const ControlClientOptions& options, const dds::DomainConfig& domain,
                       std::ostream& out, std::ostream& err);
int run_status_client(double timeout, const dds::DomainConfig& domain, std::ostream& out,
                      std::ostream& err);

// One line of a SimStatus: "paused=0 drives=command sim_time=1.234 ...".
std::string describe(const mato_msg_SimStatus& status);

}  // namespace mato::sim_service
