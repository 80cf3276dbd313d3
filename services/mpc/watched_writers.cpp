#include "watched_writers.hpp"

#include <string>

#include "mato/dds/topics.hpp"

namespace mato::mpc_service {

std::vector<dds::ExpectedWriters> watched_writers(const ServiceConfig& config) {
  return {{std::string(dds::topics::trajectory.name), {"mato-cen", "mato"}},
          {std::string(dds::topics::execution_request.name), {"mato"}},
          {std::string(dds::topics::estop.name), config.estop_writers}};
}

}  // namespace mato::mpc_service
