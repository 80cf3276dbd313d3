// SimControl, SimStatus (every numeric field of the status within its range, validate.hpp).
#include "validator.hpp"

namespace mato::dds {

using detail::Validator;

std::optional<std::string> validate(const mato_msg_SimControl& msg) {
  Validator v("SimControl");
  detail::check_header(v, msg.header);
  v.enumerator("request", msg.request, mato_msg_SIM_SET_GRAVITY);
  v.enumerator("spawn", msg.spawn, mato_msg_SIM_SPAWN_AIR);
  v.non_negative("drop_height", msg.drop_height);
  if (msg.request == mato_msg_SIM_STEP && msg.steps == 0)
    v.fail("steps", "= 0: SIM_STEP needs at least one step");
  v.finite("gravity", msg.gravity);
  return std::move(v).result();
}

std::optional<std::string> validate(const mato_msg_SimStatus& msg) {
  Validator v("SimStatus");
  detail::check_header(v, msg.header);
  v.enumerator("clock", msg.clock, mato_msg_SIM_CLOCK_LOCKSTEP);
  v.enumerator("drives", msg.drives, mato_msg_SIM_DRIVES_OFF);
  v.ns_in_range("sim_time_ns", msg.sim_time_ns, 0, kMaxStatusNs);
  v.counts_at_most({{"arm_refusals", msg.arm_refusals},
                    {"steps", msg.steps},
                    {"resets", msg.resets},
                    {"overruns", msg.overruns},
                    {"commands_received", msg.commands_received},
                    {"commands_accepted", msg.commands_accepted},
                    {"commands_rejected", msg.commands_rejected},
                    {"command_timeouts", msg.command_timeouts},
                    {"controls_handled", msg.controls_handled}},
                   kMaxStatusCount);
  v.in_range("real_time_factor", msg.real_time_factor, 0.0, kMaxRealTimeFactor);
  v.bounded("gravity", msg.gravity, kMaxGravity);
  v.enumerator("last_control_request", msg.last_control_request, mato_msg_SIM_SET_GRAVITY);
  v.terminated("message", msg.message);
  return std::move(v).result();
}

}  // namespace mato::dds
