#pragma once
// The e-stop as the simulator sees it, with the gateway's semantics (docs/gateway.md): a source
// (an instance of the keyed EStop topic) is engaged from an `engaged: true` sample until its
// own `engaged: false`; a source whose writer disappears or disposes its instance stays
// engaged. Every `engaged: false` sample is also a request to clear the latch, which the
// command gate grants only once no source is engaged. Malformed samples are ignored and counted.
#include <cstdint>
#include <map>
#include <string>

#include "mato/dds/reader.hpp"
#include "mato/dds/topics.hpp"

namespace mato::sim_service {

struct EStopEvents {
  bool changed = false;          // engaged() changed
  bool clear_requested = false;  // an `engaged: false` sample arrived
};

class EStopMonitor {
 public:
  explicit EStopMonitor(const dds::Participant& participant);
  // Takes what arrived.
  EStopEvents poll();
  bool engaged() const { return !engaged_sources_.empty(); }
  // "source: reason" of the engaged sources, for logs.
  std::string describe() const;
  std::uint64_t malformed() const { return malformed_; }

 private:
  dds::Reader<mato_msg_EStop> reader_;
  std::map<std::string, std::string, std::less<>> engaged_sources_;  // source -> reason
  std::uint64_t malformed_ = 0;
};

}  // namespace mato::sim_service
