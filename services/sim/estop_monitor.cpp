#include "estop_monitor.hpp"

#include "mato/dds/validate.hpp"

namespace mato::sim_service {

EStopMonitor::EStopMonitor(const dds::Participant& participant) : reader_(participant, dds::topics::estop) {}

EStopEvents EStopMonitor::poll() {
  const bool before = engaged();
  EStopEvents events;
  // take() skips instance-state changes without data: a vanished writer releases nothing.
  for (const auto& received : reader_.take(32)) {
    const mato_msg_EStop& msg = received.data.get();
    if (dds::validate(msg)) {
      ++malformed_;
      continue;
    }
    const std::string_view source = dds::text_of(msg.source);
    if (msg.engaged) {
      engaged_sources_[std::string(source)] = std::string(dds::text_of(msg.reason));
    } else {
      if (auto it = engaged_sources_.find(source); it != engaged_sources_.end()) engaged_sources_.erase(it);
      events.clear_requested = true;
    }
  }
  events.changed = engaged() != before;
  return events;
}

std::string EStopMonitor::describe() const {
  std::string out;
  for (const auto& [source, reason] : engaged_sources_) {
    if (!out.empty()) out += "; ";
    out += source + ": " + reason;
  }
  return out;
}

}  // namespace mato::sim_service
