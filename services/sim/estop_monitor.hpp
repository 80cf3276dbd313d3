#pragma once
// The e-stop as the simulator sees it: engaged while any source's latest EStop sample says so
// (sources are instances of the keyed topic; a disposed or unregistered source counts as
// released). Malformed samples are ignored and counted.
#include <cstdint>
#include <map>
#include <string>

#include "mato/dds/reader.hpp"
#include "mato/dds/topics.hpp"

namespace mato::sim_service {

class EStopMonitor {
 public:
  explicit EStopMonitor(const dds::Participant& participant);
  // Takes what arrived; true if engaged() changed.
  bool poll();
  bool engaged() const { return !engaged_sources_.empty(); }
  // "source: reason" of the engaged sources, for logs.
  std::string describe() const;
  std::uint64_t malformed() const { return malformed_; }

 private:
  dds::Reader<mato_msg_EStop> reader_;
  std::map<dds_instance_handle_t, std::string> engaged_sources_;
  std::uint64_t malformed_ = 0;
};

}  // namespace mato::sim_service
