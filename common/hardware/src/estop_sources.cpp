#include "mato/hardware/estop_sources.hpp"

namespace mato::hardware {

void EStopSources::apply(std::string_view source, bool engaged) {
  auto it = sources_.find(source);
  if (it == sources_.end()) it = sources_.emplace(std::string(source), false).first;
  if (it->second != engaged) engaged_count_ += engaged ? 1 : -1;
  it->second = engaged;
}

std::vector<std::string> EStopSources::engaged_sources() const {
  std::vector<std::string> names;
  for (const auto& [name, engaged] : sources_)
    if (engaged) names.push_back(name);
  return names;
}

}  // namespace mato::hardware
