#pragma once
// The topics that start or stop the robot through mato-mpc, and the processes that write them
// in a deployment (dds::IntruderWatch names any other writer in the log and ControllerStatus):
//   mato/trajectory         mato-cen (its plans); `mato` (`mato execute --plan FILE`,
//                           `mato campaign`: plan files published as they are flown)
//   mato/execution_request  `mato` (`mato execute`)
//   mato/estop              `mato` (`mato estop`) and whatever the config adds (estop_writers)
#include <vector>

#include "mato/dds/intruder_watch.hpp"
#include "service_config.hpp"

namespace mato::mpc_service {

std::vector<dds::ExpectedWriters> watched_writers(const ServiceConfig& config);

}  // namespace mato::mpc_service
