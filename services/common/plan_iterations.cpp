#include "plan_iterations.hpp"

#include "mato/dds/convert_plan.hpp"

namespace mato::service {

mato_msg_IterationSummary to_summary(const consensus::IterationRecord& record) {
  mato_msg_IterationSummary summary{};
  summary.iteration = static_cast<std::uint32_t>(record.iteration);
  summary.cen_solve_time_s = record.cen_s;
  summary.wbd_solve_time_s = record.wbd_s;
  summary.residuals = dds::to_msg(record.residuals);
  summary.wbd_ran = record.wbd_ran;
  return summary;
}

consensus::IterationRecord from_summary(const mato_msg_IterationSummary& summary) {
  consensus::IterationRecord record;
  record.iteration = static_cast<int>(summary.iteration);
  record.cen_s = summary.cen_solve_time_s;
  record.wbd_s = summary.wbd_solve_time_s;
  record.residuals = dds::from_msg(summary.residuals);
  record.wbd_ran = summary.wbd_ran;
  return record;
}

}  // namespace mato::service
