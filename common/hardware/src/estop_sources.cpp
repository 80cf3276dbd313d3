#include "mato/hardware/estop_sources.hpp"

#include <algorithm>

#include "mato/core/state_file.hpp"

namespace mato::hardware {

void EStopSources::apply(std::string_view source, std::uint64_t writer, bool engaged) {
  writers_[{std::string(source), writer}] = engaged;
  if (!engaged) {
    // Restored names are stored as the state file stores them.
    if (auto it = restored_.find(state_record_text(std::string(source))); it != restored_.end())
      restored_.erase(it);
    unknown_ = false;
  }
}

bool EStopSources::writers_alive(const std::vector<std::uint64_t>& alive) {
  bool orphaned = false;
  for (auto it = writers_.begin(); it != writers_.end();) {
    if (std::find(alive.begin(), alive.end(), it->first.second) != alive.end()) {
      ++it;
      continue;
    }
    if (it->second) {
      restored_.insert(state_record_text(it->first.first));
      orphaned = true;
    }
    it = writers_.erase(it);
  }
  return orphaned;
}

bool EStopSources::has_writer_latches() const {
  return std::any_of(writers_.begin(), writers_.end(),
                     [](const auto& entry) { return entry.second; });
}

void EStopSources::restore(const std::vector<std::string>& sources) {
  for (const std::string& source : sources)
    if (source == kUnknownSource) {
      unknown_ = true;
    } else {
      restored_.insert(state_record_text(source));
    }
}

void EStopSources::restore_unknown() { unknown_ = true; }

bool EStopSources::engaged() const {
  if (unknown_ || !restored_.empty()) return true;
  return std::any_of(writers_.begin(), writers_.end(),
                     [](const auto& entry) { return entry.second; });
}

std::vector<std::string> EStopSources::engaged_sources() const {
  std::set<std::string> names(restored_.begin(), restored_.end());
  for (const auto& [key, engaged] : writers_)
    if (engaged) names.insert(key.first);
  if (unknown_) names.insert(kUnknownSource);
  return {names.begin(), names.end()};
}

}  // namespace mato::hardware
