#pragma once
// E-stop state over all its sources (EStop is keyed by source): the robot is stopped while any
// source is engaged. A source stays engaged until it says otherwise; a source that goes away
// (its writer gone) is not a release.
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace mato::hardware {

class EStopSources {
 public:
  void apply(std::string_view source, bool engaged);
  bool engaged() const { return engaged_count_ > 0; }
  std::vector<std::string> engaged_sources() const;

 private:
  std::map<std::string, bool, std::less<>> sources_;
  int engaged_count_ = 0;
};

}  // namespace mato::hardware
