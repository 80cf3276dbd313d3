#include "estop_latch.hpp"

#include <spdlog/fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "mato/dds/validate.hpp"

namespace mato::service {

hardware::EStopState EStopLatch::restore(const std::filesystem::path& file,
                                         hardware::EStopSources& sources) {
  return hardware::EStopState(file, sources);  // throws if the latch cannot be persisted
}

EStopLatch::EStopLatch(const dds::Participant& participant, const std::filesystem::path& file,
                       std::string service)
    : service_(std::move(service)), reader_(participant, dds::topics::estop),
      state_(restore(file, sources_)) {
  if (!state_.restore_problem().empty())
    spdlog::error("{}: e-stop state unreadable, starting e-stopped (any release clears it): {}",
                  service_, state_.restore_problem());
  if (sources_.engaged())
    spdlog::warn("{}: e-stop latched before this start, still engaged: {} ({})", service_,
                 fmt::join(sources_.engaged_sources(), ", "), file.string());
}

EStopEvents EStopLatch::poll() {
  const bool before = engaged();
  EStopEvents events;
  // take() skips instance-state changes without data: a vanished writer releases nothing.
  for (const auto& received : reader_.take_valid(32)) {
    const mato_msg_EStop& msg = received.data.get();
    const std::string_view source = dds::text_of(msg.source);
    unsaved_ = true;
    sources_.apply(source, received.meta.publication, msg.engaged);
    if (msg.engaged) {
      reasons_[std::string(source)] = std::string(dds::text_of(msg.reason));
    } else {
      events.clear_requested = true;
    }
    spdlog::warn("{}: e-stop from '{}' (writer {:x}): {} ({})", service_, source,
                 received.meta.publication, msg.engaged ? "ENGAGED" : "released",
                 dds::text_of(msg.reason));
    if (!msg.engaged && sources_.engaged())
      spdlog::warn("{}: e-stop still engaged by: {}", service_,
                   fmt::join(sources_.engaged_sources(), ", "));
  }
  // A latch whose writer is gone becomes releasable by its source name (estop_sources.hpp).
  if (sources_.has_writer_latches() && sources_.writers_alive(reader_.matched_publications()))
    unsaved_ = true;
  if (unsaved_) {
    if (state_.save(sources_)) {  // writes only when the engaged names changed
      unsaved_ = false;
      persist_error_.clear();
    } else {  // the latch stays in memory; tried again on the next poll
      persist_error_ = state_.error();
    }
  }
  events.changed = engaged() != before;
  return events;
}

std::string EStopLatch::describe() const {
  std::string out;
  for (const std::string& source : sources_.engaged_sources()) {
    if (!out.empty()) out += "; ";
    const auto reason = reasons_.find(source);
    out += source + ": " +
           (reason != reasons_.end() ? reason->second : std::string("latched before this start"));
  }
  return out;
}

ArmRequests::ArmRequests(const dds::Participant& participant, std::string service)
    : service_(std::move(service)), reader_(participant, dds::topics::arm) {}

std::size_t ArmRequests::poll(const std::function<bool()>& arm, const std::function<void()>& disarm,
                              const EStopLatch& latch) {
  std::vector<dds::Received<mato_msg_ArmRequest>> requests = reader_.take_valid(8);
  for (auto& received : requests) {
    const mato_msg_ArmRequest& msg = received.data.get();
    const std::string_view source = dds::text_of(msg.source);
    if (!msg.arm) {
      disarm();
      spdlog::warn("{}: disarmed by '{}' ({}): damping", service_, source,
                   dds::text_of(msg.reason));
    } else if (arm()) {
      spdlog::warn("{}: ARMED by '{}' ({}): the legs follow the commands", service_, source,
                   dds::text_of(msg.reason));
    } else {
      spdlog::warn("{}: arm from '{}' refused: e-stop latched ({})", service_, source,
                   fmt::join(latch.engaged_sources(), ", "));
    }
  }
  return requests.size();
}

}  // namespace mato::service
