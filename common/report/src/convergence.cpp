#include "mato/report/convergence.hpp"

#include "mato/consensus/options.hpp"

namespace mato::report {

std::optional<int> settled_after(const std::vector<IterationTimes>& iterations,
                                 double relative_change) {
  const IterationTimes* previous = nullptr;
  for (const IterationTimes& it : iterations) {
    if (!it.wbd_ran) continue;  // compared nothing
    if (previous && consensus::settled(previous->residuals, it.residuals, relative_change))
      return it.iteration;
    previous = &it;
  }
  return std::nullopt;
}

}  // namespace mato::report
