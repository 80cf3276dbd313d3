#include "mato/dds/waitset.hpp"

#include <algorithm>

namespace mato::dds {

GuardCondition::GuardCondition(const Participant& participant)
    : guard_(check_entity(dds_create_guardcondition(participant.handle()),
                          "creating a guard condition")) {}

void GuardCondition::trigger() const {
  check(dds_set_guardcondition(guard_.handle(), true), "triggering a guard condition");
}
void GuardCondition::reset() const {
  check(dds_set_guardcondition(guard_.handle(), false), "resetting a guard condition");
}

bool GuardCondition::triggered() const {
  bool value = false;
  check(dds_read_guardcondition(guard_.handle(), &value), "reading a guard condition");
  return value;
}

WaitSet::WaitSet(const Participant& participant)
    : waitset_(check_entity(dds_create_waitset(participant.handle()), "creating a waitset")),
      stop_guard_(participant) {
  stop_when(stop_guard_);
}

void WaitSet::attach(dds_entity_t condition, std::function<void()> handler, Entity owned) {
  // The attach argument is the index of the entry, so a wakeup finds its handler directly.
  check(
      dds_waitset_attach(waitset_.handle(), condition, static_cast<dds_attach_t>(attached_.size())),
      "attaching a condition to a waitset");
  attached_.push_back({condition, std::move(handler), std::move(owned)});
  triggered_.resize(attached_.size());
}

void WaitSet::on_data(const ReaderBase& reader, std::function<void()> handler) {
  Entity condition = check_entity(dds_create_readcondition(reader.handle(), DDS_ANY_STATE),
                                  "creating a read condition on " + reader.topic_name());
  const dds_entity_t handle = condition.handle();
  attach(handle, std::move(handler), std::move(condition));
}

void WaitSet::on_trigger(const GuardCondition& guard, std::function<void()> handler) {
  attach(guard.handle(), std::move(handler), Entity());
}

void WaitSet::stop_when(const GuardCondition& guard) {
  attach(guard.handle(), nullptr, Entity());
  stop_conditions_.push_back(guard.handle());
}

bool WaitSet::stop_requested() const {
  return std::any_of(stop_conditions_.begin(), stop_conditions_.end(), [](dds_entity_t guard) {
    bool triggered = false;
    return dds_read_guardcondition(guard, &triggered) == DDS_RETCODE_OK && triggered;
  });
}

std::size_t WaitSet::dispatch(Nanoseconds timeout) {
  const dds_return_t n =
      check(dds_waitset_wait(waitset_.handle(), triggered_.data(), triggered_.size(), timeout),
            "waiting on a waitset");
  for (dds_return_t i = 0; i < n && i < static_cast<dds_return_t>(triggered_.size()); ++i) {
    const auto& entry = attached_.at(static_cast<std::size_t>(triggered_[i]));
    if (entry.handler) entry.handler();
  }
  return static_cast<std::size_t>(n);
}

bool WaitSet::run(Nanoseconds timeout) {
  const bool forever = timeout == DDS_INFINITY;
  const Nanoseconds deadline = forever ? 0 : monotonic_ns() + timeout;
  while (!stop_requested()) {
    const Nanoseconds left = forever ? DDS_INFINITY : deadline - monotonic_ns();
    if (left <= 0) return false;
    dispatch(left);
  }
  return true;
}

}  // namespace mato::dds
