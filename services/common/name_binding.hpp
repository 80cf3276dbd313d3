#pragma once
// The planning services' one rule for who speaks for a name (a mato-cen's, a mato-wbd's): a
// name belongs to the DDS participant that heartbeats it (its writer's GUID, assigned by
// discovery, dds/origin.hpp). While that participant is alive (heard within its heartbeat's
// lease, not stopping), a heartbeat naming it from any other participant is refused, so that a
// sender on an unsecured domain cannot stop, revive or speak for it by writing its name. Once
// it is dead a new participant may take the name (the process restarted). A reserved name (the
// service's own) belongs to its participant for good. At most `capacity` names: when full, the
// names silent for ten leases are forgotten, and a new name is refused if that frees none.
// Used by mato-cen's planner and worker rosters and mato-wbd's planner gate, which keep what
// else they know of a name in `Extra`. Not thread-safe.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "mato/core/clock.hpp"

namespace mato::planning {

// What a heartbeat says about its name.
struct Heartbeat {
  Nanoseconds lease = 0;  // silence after which its participant counts as dead
  bool stopping = false;  // it says it stops: the name is free at once
};

// A name's participant and when it was last heard.
struct Bound {
  std::string participant;
  Nanoseconds last_heard = 0;
  Heartbeat heartbeat;
  bool alive(Nanoseconds now) const {
    return !heartbeat.stopping && now - last_heard <= heartbeat.lease;
  }
};

// Why a name is not alive, for a log line ("was never heard", "stopped", "went silent: no
// heartbeat for 3.2 s, timeout 3.0 s"); nullopt while it is. `bound` is null for an unknown name.
std::optional<std::string> why_dead(const Bound* bound, Nanoseconds now);

// The refusals' sentences: `topic` names the heartbeat ("PlannerStatus"), `kind` what it names
// ("planner").
struct BindingWords {
  std::string topic;
  std::string kind;
  std::string sender_left(const std::string& name) const;
  std::string full(const std::string& name, std::size_t capacity) const;
  std::string taken(const std::string& name, const std::string& from,
                    const std::string& holder) const;
  std::string reserved(const std::string& name, const std::string& from,
                       const std::string& hint) const;
};

struct NoExtra {};

template <class Extra = NoExtra> class NameBinding {
 public:
  struct Entry : Bound {
    Extra extra{};
  };

  NameBinding(BindingWords words, std::size_t capacity)
      : words_(std::move(words)), capacity_(capacity) {}

  // `name` belongs to `participant` for good; heartbeats naming it from elsewhere are refused
  // with `hint` (what the operator should do). Its own heartbeats are ignored.
  void reserve(std::string name, std::string participant, std::string hint) {
    reserved_ = Reserved{std::move(name), std::move(participant), std::move(hint)};
  }

  // A heartbeat naming `name` from `participant` ("" when its writer has left): nullopt when
  // taken (find(name) then holds it), else why it was refused (one sentence for the log).
  std::optional<std::string> heard(const std::string& name, const std::string& participant,
                                   Heartbeat heartbeat, Nanoseconds now) {
    if (reserved_ && name == reserved_->name) {
      if (participant == reserved_->participant) return std::nullopt;
      return words_.reserved(name, participant, reserved_->hint);
    }
    if (participant.empty()) return words_.sender_left(name);
    auto it = names_.find(name);
    if (it == names_.end()) {
      if (names_.size() >= capacity_) forget_silent(now);
      if (names_.size() >= capacity_) return words_.full(name, capacity_);
      it = names_.emplace(name, Entry{}).first;
    } else if (it->second.participant != participant && it->second.alive(now)) {
      return words_.taken(name, participant, it->second.participant);
    }
    Entry& e = it->second;
    e.participant = participant;
    e.last_heard = now;
    e.heartbeat = heartbeat;
    return std::nullopt;
  }

  // The participant `name` belongs to (nullopt: none yet).
  std::optional<std::string> participant_of(const std::string& name) const {
    if (reserved_ && name == reserved_->name) return reserved_->participant;
    const Entry* e = find(name);
    if (!e) return std::nullopt;
    return e->participant;
  }
  // Whether `participant` is the one `name` belongs to.
  bool speaks_for(const std::string& name, const std::string& participant) const {
    return !participant.empty() && participant_of(name) == participant;
  }
  // A reserved name is always alive.
  bool alive(const std::string& name, Nanoseconds now) const {
    if (reserved_ && name == reserved_->name) return true;
    const Entry* e = find(name);
    return e && e->alive(now);
  }
  std::optional<std::string> dead(const std::string& name, Nanoseconds now) const {
    if (reserved_ && name == reserved_->name) return std::nullopt;
    return why_dead(find(name), now);
  }
  // Other proof than a heartbeat that `name`'s participant lives (a stopping name stays so).
  void refresh(const std::string& name, Nanoseconds now) {
    if (Entry* e = find(name)) e->last_heard = now;
  }

  // Names heard (not the reserved one).
  Entry* find(const std::string& name) {
    auto it = names_.find(name);
    return it == names_.end() ? nullptr : &it->second;
  }
  const Entry* find(const std::string& name) const {
    auto it = names_.find(name);
    return it == names_.end() ? nullptr : &it->second;
  }
  const std::map<std::string, Entry>& entries() const { return names_; }

 private:
  struct Reserved {
    std::string name;
    std::string participant;
    std::string hint;
  };
  void forget_silent(Nanoseconds now) {
    std::erase_if(names_, [&](const auto& n) {
      return now - n.second.last_heard > 10 * n.second.heartbeat.lease;
    });
  }

  BindingWords words_;
  std::size_t capacity_;
  std::optional<Reserved> reserved_;
  std::map<std::string, Entry> names_;
};

}  // namespace mato::planning
