#pragma once
// The words of PlanStatus.error while a plan is RUNNING in its whole-body phase with no worker
// to give it to (PlanStatus.worker ""): mato-cen writes kWaitingForWorker and why, e.g.
// "waiting for a worker: no mato-wbd worker on the roster: none heard yet", and clears it once
// a worker takes the solve. A client that follows the plan (mato plan --worker-wait) tells the
// case where no worker at all is alive, which only a worker joining can end, by
// kNoWorkerOnRoster in it. (The IDL has no field for it; the error string is the contract.)
#include <string_view>

namespace mato::dds {

inline constexpr std::string_view kWaitingForWorker = "waiting for a worker: ";
inline constexpr std::string_view kNoWorkerOnRoster = "no mato-wbd worker on the roster";

}  // namespace mato::dds
