#pragma once
// Communication status events of readers and writers (matches, missed deadlines, QoS
// mismatches, liveliness). Handlers run on a Cyclone thread while the event is reported:
// keep them short and thread-safe (set an atomic, push to a queue, log).
#include <cstdint>
#include <functional>
#include <string_view>

namespace mato::dds {

struct MatchedStatus {
  std::uint32_t total_count = 0;    // ever matched
  std::uint32_t current_count = 0;  // matched now
  std::int32_t current_count_change = 0;
};

// Deadline missed, liveliness lost, sample lost or rejected: a running count.
struct CountStatus {
  std::uint32_t total_count = 0;
  std::int32_t total_count_change = 0;
};

struct IncompatibleQosStatus {
  std::uint32_t total_count = 0;
  std::int32_t total_count_change = 0;
  std::string_view last_policy;  // e.g. "deadline", "reliability", "durability"
};

struct LivelinessChangedStatus {
  std::uint32_t alive_count = 0;      // matched writers that are alive
  std::uint32_t not_alive_count = 0;  // matched writers whose lease expired
  std::int32_t alive_count_change = 0;
  std::int32_t not_alive_count_change = 0;
};

// Unset handlers are not installed.
struct WriterEvents {
  std::function<void(const MatchedStatus&)> on_matched;
  std::function<void(const CountStatus&)> on_deadline_missed;
  std::function<void(const IncompatibleQosStatus&)> on_incompatible_qos;
  std::function<void(const CountStatus&)> on_liveliness_lost;
};

struct ReaderEvents {
  std::function<void(const MatchedStatus&)> on_matched;
  std::function<void(const CountStatus&)> on_deadline_missed;
  std::function<void(const IncompatibleQosStatus&)> on_incompatible_qos;
  std::function<void(const LivelinessChangedStatus&)> on_liveliness_changed;
  std::function<void(const CountStatus&)> on_sample_lost;
  std::function<void(const CountStatus&)> on_sample_rejected;
};

// Name of a DDS QoS policy id as reported in incompatible-QoS statuses.
std::string_view qos_policy_name(std::uint32_t policy_id);

}  // namespace mato::dds
