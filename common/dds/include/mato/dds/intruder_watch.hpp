#pragma once
// Who writes the topics a service obeys. On an unsecured domain anyone may write JointCommand
// or ExecutionRequest, and a service's reader takes it like any other sample; the watch names
// such writers in the service's log and status, so that a stranger is seen while it writes.
// It reads Cyclone's built-in topics (DCPSParticipant, DCPSPublication) and reports every
// writer of a watched topic whose participant's process (the `__ProcessName` Cyclone
// announces, its base name) is not one the topic expects: once per (participant, topic), the
// service's own participant never. It does not block anything: the service's own rules
// (validation, arming, safe starts) still decide what a sample does; under DDS Security the
// permissions keep such writers from being matched at all (docs/dds.md, "Security").
// A thread of its own polls every `period`; it is joined when the object is destroyed.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "mato/core/clock.hpp"
#include "mato/dds/entity.hpp"
#include "mato/dds/participant.hpp"

namespace mato::dds {

struct ExpectedWriters {
  std::string topic;                   // the full name, e.g. topics::joint_command.name
  std::vector<std::string> processes;  // process base names allowed to write it ("mato-mpc")
};

struct Intruder {
  std::string topic;
  std::string participant;  // its GUID, 32 hex digits
  std::string process;      // as announced ("" when it announced none)
  std::string where;        // "NetworkAddresses=..., Pid=..., Hostname=..." as announced
  std::string expected;     // the processes that may write it ("mato-mpc")
  // One line for a log or a status message.
  std::string describe() const;
};

class IntruderWatch {
 public:
  static constexpr std::size_t kMaxReported = 1024;  // (participant, topic) pairs remembered

  using Callback = std::function<void(const Intruder&)>;
  // `on_intruder` runs on the watch's thread, once per new intruder, after the log line.
  IntruderWatch(const Participant& participant, std::vector<ExpectedWriters> expected,
                Callback on_intruder = {}, Nanoseconds period = 250'000'000);
  ~IntruderWatch();
  IntruderWatch(const IntruderWatch&) = delete;
  IntruderWatch& operator=(const IntruderWatch&) = delete;

  // Intruders reported since start, and the newest one.
  std::uint64_t count() const;
  std::optional<Intruder> latest() const;

 private:
  struct Announced {
    std::string process;
    std::string where;
  };
  struct Pending {
    std::string topic;
    std::string participant;
  };
  void run();
  void check();

  std::string self_;
  std::map<std::string, std::set<std::string>> expected_;  // topic -> process names
  Callback on_intruder_;
  Nanoseconds period_;
  Entity participants_, publications_;
  std::map<std::string, Announced> announced_;  // alive participants (watch thread)
  std::vector<Pending> pending_;                // writers whose participant was not announced yet
  std::set<std::pair<std::string, std::string>> reported_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::uint64_t count_ = 0;
  std::optional<Intruder> latest_;
  std::thread thread_;
};

}  // namespace mato::dds
