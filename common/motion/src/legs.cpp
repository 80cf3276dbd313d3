#include "mato/motion/legs.hpp"

namespace mato::motion {

std::optional<int> leg_index(std::string_view name) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (kLegNames[static_cast<std::size_t>(leg)] == name) return leg;
  }
  return std::nullopt;
}

std::string to_string(const ContactSet& contacts) {
  std::string out;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!contacts[static_cast<std::size_t>(leg)]) continue;
    if (!out.empty()) out += "+";
    out += leg_name(leg);
  }
  return out.empty() ? "flight" : out;
}

}  // namespace mato::motion
