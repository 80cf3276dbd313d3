#pragma once
// A plan's iterations as PlanStatus carries them (IterationSummary): mato-cen writes them and
// `mato plan` reads them back through these two conversions, so both ends mean the same by
// wbd_ran and agree on the plan's final residuals (consensus::final_residuals: those of the
// last iteration whose WBD solve returned), whatever the time the solves took.
#include "mato/consensus/plan_result.hpp"
#include "mato/dds/messages.hpp"

namespace mato::service {

mato_msg_IterationSummary to_summary(const consensus::IterationRecord& record);
// The record's iteration, solve times, residuals and wbd_ran; its solver statuses, messages and
// iteration counts keep their defaults (PlanStatus carries none of them).
consensus::IterationRecord from_summary(const mato_msg_IterationSummary& summary);

}  // namespace mato::service
