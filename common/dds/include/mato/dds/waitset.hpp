#pragma once
// Waiting on several things at once (data on readers, guard conditions) and dispatching to a
// handler per thing, with a clean stop from another thread or a signal (see signal_stop.hpp).
#include <functional>
#include <vector>

#include "mato/core/clock.hpp"
#include "mato/dds/entity.hpp"
#include "mato/dds/participant.hpp"
#include "mato/dds/reader.hpp"

namespace mato::dds {

// A condition that code triggers by hand; trigger() is thread-safe.
class GuardCondition {
 public:
  explicit GuardCondition(const Participant& participant);
  dds_entity_t handle() const { return guard_.handle(); }
  void trigger() const;
  void reset() const;
  bool triggered() const;

 private:
  Entity guard_;
};

class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);

  // `handler` runs from dispatch() whenever the reader has samples; it should take them
  // (a handler that leaves them makes every dispatch return at once).
  void on_data(const ReaderBase& reader, std::function<void()> handler);
  // `handler` runs from dispatch() while the guard is triggered; it should reset it.
  void on_trigger(const GuardCondition& guard, std::function<void()> handler);
  // run() returns once this guard is triggered (e.g. SignalStop::guard()).
  void stop_when(const GuardCondition& guard);

  // Waits up to `timeout` for any attached condition, runs the handlers of those that
  // triggered, and returns how many did (0: timeout).
  std::size_t dispatch(Nanoseconds timeout);
  // dispatch() until stopped (stop() or a stop_when guard); false if `timeout` ran out first
  // (the default never runs out).
  bool run(Nanoseconds timeout = DDS_INFINITY);
  // Makes run() return; thread-safe.
  void stop() const { stop_guard_.trigger(); }
  bool stop_requested() const;

 private:
  struct Attached {
    dds_entity_t condition;
    std::function<void()> handler;  // empty for stop conditions
    Entity owned;                   // read conditions created here
  };
  void attach(dds_entity_t condition, std::function<void()> handler, Entity owned);

  Entity waitset_;
  GuardCondition stop_guard_;
  std::vector<Attached> attached_;
  std::vector<dds_entity_t> stop_conditions_;
  std::vector<dds_attach_t> triggered_;  // dispatch's buffer, one slot per attached condition
};

}  // namespace mato::dds
