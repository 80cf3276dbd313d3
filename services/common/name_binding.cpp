#include "name_binding.hpp"

#include <spdlog/fmt/fmt.h>

#include "sender_cache.hpp"

namespace mato::planning {

std::optional<std::string> why_dead(const Bound* bound, Nanoseconds now) {
  if (!bound) return "was never heard";
  if (bound->heartbeat.stopping) return "stopped";
  if (now - bound->last_heard > bound->heartbeat.lease)
    return fmt::format("went silent: no heartbeat for {:.1f} s, timeout {:.1f} s",
                       to_seconds(now - bound->last_heard), to_seconds(bound->heartbeat.lease));
  return std::nullopt;
}

std::string BindingWords::sender_left(const std::string& name) const {
  return fmt::format(
      "a {} naming '{}' from a writer that has left: refused (its sender is unknown)", topic, name);
}

std::string BindingWords::full(const std::string& name, std::size_t capacity) const {
  return fmt::format("a {} naming '{}': refused, {} {}s are known already", topic, name, capacity,
                     kind);
}

std::string BindingWords::taken(const std::string& name, const std::string& from,
                                const std::string& holder) const {
  return fmt::format(
      "a {} naming '{}' from participant {}: refused, participant {} heartbeats that {}", topic,
      name, short_guid(from), short_guid(holder), kind);
}

std::string BindingWords::reserved(const std::string& name, const std::string& from,
                                   const std::string& hint) const {
  return fmt::format("a {} from participant {} names this {}, '{}': refused ({})", topic,
                     short_guid(from), kind, name, hint);
}

}  // namespace mato::planning
