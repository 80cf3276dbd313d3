#pragma once
// Named QoS profiles: every topic of mato uses one of these, chosen in topics.hpp, so that
// both ends of a topic agree by construction. A profile is a plain value; adjust a copy with
// the with_* functions (e.g. a deadline) where one process needs more.
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

#include <dds/dds.h>

#include "mato/core/clock.hpp"

namespace mato::dds {

enum class Reliability { BestEffort, Reliable };
enum class Durability { Volatile, TransientLocal };

struct QosProfile {
  std::string_view name;
  Reliability reliability = Reliability::Reliable;
  Durability durability = Durability::Volatile;
  int history_depth = 1;  // keep-last depth per instance; 0 keeps all
  // Maximum period between samples of an instance; 0 for none. A reader's requested
  // deadline matches only writers that offer one at least as strict (offered <= requested).
  Nanoseconds deadline = 0;
  // Automatic liveliness lease; 0 for infinite. As with the deadline, offered <= requested.
  Nanoseconds liveliness_lease = 0;
  // How long a reliable write may block on a full history before failing.
  Nanoseconds max_blocking = 100'000'000;

  QosProfile with_deadline(Nanoseconds period) const;
  QosProfile with_liveliness_lease(Nanoseconds lease) const;
  QosProfile with_history_depth(int depth) const;
};

namespace profiles {
// Streams where only the newest value matters (RobotState at 1 kHz): a lost sample is
// replaced by the next one sooner than a retransmission could arrive.
inline constexpr QosProfile sensor_data{.name = "sensor_data",
                                        .reliability = Reliability::BestEffort,
                                        .durability = Durability::Volatile,
                                        .history_depth = 1};
// Commands to actuators: delivered reliably, but only the newest counts and a stale one is
// never replayed to a late joiner.
inline constexpr QosProfile command{.name = "command",
                                    .reliability = Reliability::Reliable,
                                    .durability = Durability::Volatile,
                                    .history_depth = 1};
// State that a process joining later must still see (plans, trajectories, status, e-stop):
// the writer keeps the newest sample of every instance and sends it to new readers.
inline constexpr QosProfile latched{.name = "latched",
                                    .reliability = Reliability::Reliable,
                                    .durability = Durability::TransientLocal,
                                    .history_depth = 1};
}  // namespace profiles

// All named profiles, and lookup by name (for configuration files); an unknown name fails
// listing the known ones.
std::span<const QosProfile> all_profiles();
const QosProfile& qos_profile(std::string_view name);

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

// The Cyclone QoS object for a profile (for readers, writers and topics alike).
QosPtr make_qos(const QosProfile& profile);

}  // namespace mato::dds
