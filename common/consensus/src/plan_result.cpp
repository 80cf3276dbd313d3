#include "mato/consensus/plan_result.hpp"

namespace mato::consensus {

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::Done: return "done";
    case PlanStatus::Failed: return "failed";
    case PlanStatus::Cancelled: return "cancelled";
  }
  return "unknown";
}

double PlanResult::cen_seconds() const {
  double total = 0.0;
  for (const IterationRecord& r : iterations) total += r.cen_s;
  return total;
}

double PlanResult::wbd_seconds() const {
  double total = 0.0;
  for (const IterationRecord& r : iterations) total += r.wbd_s;
  return total;
}

motion::ConsensusResiduals PlanResult::final_residuals() const {
  for (auto it = iterations.rbegin(); it != iterations.rend(); ++it)
    if (it->wbd_ran) return it->residuals;
  return {};
}

}  // namespace mato::consensus
