#pragma once
// mato-cen's configuration (services/cen/mato-cen.yaml documents every key). The file overrides
// the defaults, the command line the file, the environment (MATO_DOMAIN_ID) the DDS domain.
#include <optional>
#include <string>

#include "mato/consensus/options.hpp"
#include "mato/dds/domain.hpp"
#include "mato/dds/validate.hpp"

namespace mato::cen_service {

// The most iterations any request may ask for: PlanStatus reports at most this many
// (mato_msg_MAX_REPORTED_ITERATIONS), and `mato plan --iterations` offers 1..64.
inline constexpr int kMaxIterations =
    static_cast<int>(dds::kMaxConsensusIterations);  // PlanStatus's range too

// Ranges of the config's times, the same in the file, on the command line and in validate().
namespace limits {
struct Seconds {
  double lo, hi;
};
inline constexpr Seconds kPlannerTimeout{0.3, 600.0};
inline constexpr Seconds kClaimWindow{0.01, 60.0};
inline constexpr Seconds kWorkerTimeout{0.05, 600.0};
inline constexpr Seconds kWorkerWait{0.0, 86400.0};
inline constexpr Seconds kWbdTimeout{0.1, 86400.0};
inline constexpr Seconds kStatusPeriod{0.01, 60.0};
}  // namespace limits

struct CenConfig {
  std::string robots_dir;        // deploy/robots
  std::string motions_dir;       // deploy/motions: motions requested by name ("": none)
  std::string planner;           // this planner's name in the fleet ("": <host>/<pid>)
  double planner_timeout = 3.0;  // s of heartbeat silence after which another planner is dead
  double claim_window = 0.3;     // s the bids for a plan are collected before they are compared
  double worker_timeout = 3.0;   // s of heartbeat silence after which a worker is dead
  double worker_wait = 30.0;     // s a plan waits for a free worker
  double wbd_timeout = 900.0;    // s one whole-body solve may take
  double status_period = 1.0;    // s between PlanStatus samples while running
  int keep_plans = 16;           // finished plans kept published
  int max_queue = 64;            // waiting requests
  int client_queue = 16;         // waiting requests from one client (DDS participant)
  int max_iterations = 16;       // consensus_iterations a request may ask for
  int max_knots = 1024;          // knots a request's motion may have (mato_msg_MAX_KNOTS at most)
  std::optional<consensus::Tolerances> tolerances;  // early stop of the alternation
  dds::DomainConfig dds = dds::DomainConfig::from_environment();
};

CenConfig load_cen_config(const std::string& path);
// Throws mato::Error naming the bad setting.
void validate(const CenConfig& config);

}  // namespace mato::cen_service
