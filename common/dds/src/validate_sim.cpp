// SimControl, SimStatus.
#include "validator.hpp"

namespace mato::dds {

using detail::Validator;

std::optional<std::string> validate(const mato_msg_SimControl& msg) {
  Validator v("SimControl");
  detail::check_header(v, msg.header);
  v.enumerator("request", msg.request, mato_msg_SIM_SET_GRAVITY);
  v.enumerator("spawn", msg.spawn, mato_msg_SIM_SPAWN_AIR);
  v.non_negative("drop_height", msg.drop_height);
  if (msg.request == mato_msg_SIM_STEP && msg.steps == 0) v.fail("steps", "= 0: SIM_STEP needs at least one step");
  v.finite("gravity", msg.gravity);
  return std::move(v).result();
}

std::optional<std::string> validate(const mato_msg_SimStatus& msg) {
  Validator v("SimStatus");
  detail::check_header(v, msg.header);
  v.enumerator("clock", msg.clock, mato_msg_SIM_CLOCK_LOCKSTEP);
  v.enumerator("drives", msg.drives, mato_msg_SIM_DRIVES_OFF);
  v.non_negative_ns("sim_time_ns", msg.sim_time_ns);
  v.non_negative("real_time_factor", msg.real_time_factor);
  v.finite("gravity", msg.gravity);
  v.enumerator("last_control_request", msg.last_control_request, mato_msg_SIM_SET_GRAVITY);
  v.terminated("message", msg.message);
  return std::move(v).result();
}

}  // namespace mato::dds
