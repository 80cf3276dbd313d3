#pragma once
// The e-stop and arming inputs of a service that drives legs (mato-gateway, mato-sim), so that
// both keep the same contract (docs/safety.md):
//
//  * EStopLatch: mato/estop latched per (source, writer) (hardware::EStopSources) and persisted
//    in a state file (hardware::EStopState), so that a service that restarts comes up still
//    stopped. Every `engaged: false` sample is also a request to clear, which the service's
//    safety logic grants only once nothing is engaged. Malformed samples are dropped and counted.
//  * ArmRequests: mato/arm (volatile: never replayed to a service that starts later). The
//    service starts disarmed and drives the legs from commands only after an operator's arm.
//
// Both only read DDS and log; what arming or an e-stop does to the legs is the caller's.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "mato/dds/participant.hpp"
#include "mato/dds/reader.hpp"
#include "mato/dds/topics.hpp"
#include "mato/hardware/estop_sources.hpp"
#include "mato/hardware/estop_state.hpp"

namespace mato::service {

struct EStopEvents {
  bool changed = false;          // engaged() changed
  bool clear_requested = false;  // an `engaged: false` sample arrived
};

class EStopLatch {
 public:
  // Restores the latch from `file` (logging what was still engaged, or that the file could not
  // be read: then engaged until any release) and proves that it can be written. Throws
  // mato::Error naming the file if not: a latch is never only in memory. `service` prefixes
  // the log lines.
  EStopLatch(const dds::Participant& participant, const std::filesystem::path& file,
             std::string service);

  // Takes what arrived, applies it, and persists the engaged sources when they changed (a
  // failed write is retried on the next poll; persist_error() says why).
  EStopEvents poll();
  bool engaged() const { return sources_.engaged(); }
  std::vector<std::string> engaged_sources() const { return sources_.engaged_sources(); }
  // "source: reason" of the engaged sources, for logs and status messages.
  std::string describe() const;
  std::uint64_t malformed() const { return reader_.rejected_count(); }
  // Empty while the latch on disk is up to date.
  const std::string& persist_error() const { return persist_error_; }
  const std::filesystem::path& file() const { return state_.path(); }

 private:
  static hardware::EStopState restore(const std::filesystem::path& file,
                                      hardware::EStopSources& sources);

  std::string service_;
  dds::Reader<mato_msg_EStop> reader_;
  hardware::EStopSources sources_;
  hardware::EStopState state_;
  std::map<std::string, std::string, std::less<>> reasons_;  // source -> the latest engaging reason
  bool unsaved_ = false;
  std::string persist_error_;
};

class ArmRequests {
 public:
  ArmRequests(const dds::Participant& participant, std::string service);
  // Applies every ArmRequest that arrived: arm() (false: refused, the e-stop being latched) or
  // disarm(); logs each, a refusal with the sources of `latch` still engaged. Returns how many.
  std::size_t poll(const std::function<bool()>& arm, const std::function<void()>& disarm,
                   const EStopLatch& latch);

 private:
  std::string service_;
  dds::Reader<mato_msg_ArmRequest> reader_;
};

}  // namespace mato::service
