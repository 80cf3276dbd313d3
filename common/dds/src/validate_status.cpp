// ControllerStatus, GatewayStatus: every numeric field finite and within its range
// (validate.hpp, "Status ranges"), named with the range when it is not.
#include <limits>
#include <numbers>

#include "validator.hpp"

namespace mato::dds {

using detail::Validator;

std::optional<std::string> validate(const mato_msg_ControllerStatus& msg) {
  Validator v("ControllerStatus");
  detail::check_header(v, msg.header);
  v.enumerator("mode", msg.mode, mato_msg_CONTROLLER_FAULT);
  v.ns_in_range("plan_time_ns", msg.plan_time_ns, 0, kMaxStatusNs);
  v.in_range("com_error", msg.com_error, 0.0, kMaxStatusDistance);
  v.in_range("orientation_error", msg.orientation_error, 0.0, std::numbers::pi);
  v.in_range("qp_solve_time_s", msg.qp_solve_time_s, 0.0, kMaxStatusSeconds);
  v.count_in("qp_iterations", msg.qp_iterations, 0, kMaxQpIterations);
  v.enumerator("qp_status", msg.qp_status, mato_msg_QP_INVALID_INPUT);
  v.count_in("qp_failures", msg.qp_failures, 0, kMaxStatusCount);
  v.count_in("overruns", msg.overruns, 0, kMaxStatusCount);
  v.terminated("message", msg.message);
  v.terminated("start_refusal", msg.start_refusal);
  v.count_in("start_refusals", msg.start_refusals, 0, kMaxStatusCount);
  v.count_in("states_rejected", msg.states_rejected, 0, kMaxStatusCount);
  v.terminated("state_rejection", msg.state_rejection);
  v.count_in("intruders", msg.intruders, 0, kMaxStatusCount);
  v.terminated("intruder", msg.intruder);
  return std::move(v).result();
}

std::optional<std::string> validate(const mato_msg_GatewayStatus& msg) {
  Validator v("GatewayStatus");
  detail::check_header(v, msg.header);
  v.enumerator("mode", msg.mode, mato_msg_GATEWAY_FAULT);
  v.counts_at_most({{"spi_cycles", msg.spi_cycles},
                    {"spi_checksum_errors", msg.spi_checksum_errors},
                    {"command_timeouts", msg.command_timeouts},
                    {"commands_accepted", msg.commands_accepted},
                    {"commands_rejected", msg.commands_rejected},
                    {"commands_clamped", msg.commands_clamped},
                    {"spi_transfer_errors", msg.spi_transfer_errors},
                    {"spi_invalid_replies", msg.spi_invalid_replies},
                    {"estops", msg.estops},
                    {"orientation_trips", msg.orientation_trips},
                    {"invalid_states", msg.invalid_states},
                    {"loop_cycles", msg.loop_cycles},
                    {"loop_overruns", msg.loop_overruns},
                    {"loop_missed_deadlines", msg.loop_missed_deadlines},
                    {"total_overruns", msg.total_overruns},
                    {"spi_zero_replies", msg.spi_zero_replies},
                    {"spi_frozen_replies", msg.spi_frozen_replies},
                    {"spi_out_of_range_replies", msg.spi_out_of_range_replies},
                    {"arm_refusals", msg.arm_refusals},
                    {"intruders", msg.intruders}},
                   kMaxStatusCount);
  // INT64_MAX before any command; any other age is as long as the gateway has run.
  v.ns_in_range("last_command_age_ns", msg.last_command_age_ns, 0,
                std::numeric_limits<std::int64_t>::max());
  v.terminated("message", msg.message);
  v.terminated("intruder", msg.intruder);
  if (msg.faults >= 2 * mato_msg_GATEWAY_FAULT_NOT_ARMED)
    v.fail("faults", "= {:#x} has bits beyond GATEWAY_FAULT_NOT_ARMED", msg.faults);
  v.ns_in_range("loop_latency_max_ns", msg.loop_latency_max_ns, 0, kMaxStatusNs);
  v.ns_in_range("loop_latency_mean_ns", msg.loop_latency_mean_ns, 0, msg.loop_latency_max_ns);
  v.ns_in_range("loop_work_max_ns", msg.loop_work_max_ns, 0, kMaxStatusNs);
  v.ns_in_range("loop_work_mean_ns", msg.loop_work_mean_ns, 0, msg.loop_work_max_ns);
  return std::move(v).result();
}

}  // namespace mato::dds
