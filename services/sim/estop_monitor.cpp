#include "estop_monitor.hpp"

#include "mato/dds/validate.hpp"

namespace mato::sim_service {

EStopMonitor::EStopMonitor(const dds::Participant& participant) : reader_(participant, dds::topics::estop) {}

bool EStopMonitor::poll() {
  const bool before = engaged();
  dds::LoanedSamples<mato_msg_EStop> samples = reader_.take_loaned(32);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const dds::SampleMeta meta = samples.meta(i);
    if (!samples.has_data(i)) {
      if (!meta.instance_alive) engaged_sources_.erase(meta.instance);
      continue;
    }
    const mato_msg_EStop& msg = samples[i];
    if (dds::validate(msg)) {
      ++malformed_;
      continue;
    }
    if (msg.engaged && meta.instance_alive) {
      engaged_sources_[meta.instance] =
          std::string(dds::text_of(msg.source)) + ": " + std::string(dds::text_of(msg.reason));
    } else {
      engaged_sources_.erase(meta.instance);
    }
  }
  return engaged() != before;
}

std::string EStopMonitor::describe() const {
  std::string out;
  for (const auto& [instance, text] : engaged_sources_) {
    if (!out.empty()) out += "; ";
    out += text;
  }
  return out;
}

}  // namespace mato::sim_service
