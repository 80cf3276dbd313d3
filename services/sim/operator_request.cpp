#include "operator_request.hpp"

#include "mato/core/error.hpp"

namespace mato::sim_service {

OperatorRequest request_of(const mato_msg_SimControl& msg, double configured_drop_height) {
  OperatorRequest r;
  r.seq = msg.header.seq;
  r.origin = "sim_control";
  switch (msg.request) {
    case mato_msg_SIM_RESET:
      r.action = OperatorAction::Reset;
      if (msg.spawn == mato_msg_SIM_SPAWN_STANDING)
        r.spawn = sim::SpawnOptions{sim::SpawnMode::Standing, 0.0};
      if (msg.spawn == mato_msg_SIM_SPAWN_AIR)
        r.spawn =
            sim::SpawnOptions{sim::SpawnMode::InAir,
                              msg.drop_height > 0.0 ? msg.drop_height : configured_drop_height};
      break;
    case mato_msg_SIM_PAUSE: r.action = OperatorAction::Pause; break;
    case mato_msg_SIM_RESUME: r.action = OperatorAction::Resume; break;
    case mato_msg_SIM_STEP:
      r.action = OperatorAction::Step;
      r.steps = msg.steps;
      break;
    case mato_msg_SIM_SET_GRAVITY:
      r.action = OperatorAction::SetGravity;
      r.gravity = Vec3(msg.gravity[0], msg.gravity[1], msg.gravity[2]);
      break;
    default: fail("SimControl.request = {} is not a request", static_cast<int>(msg.request));
  }
  return r;
}

std::optional<std::string> out_of_range(const mato_msg_SimControl& msg) {
  const Vec3 g(msg.gravity[0], msg.gravity[1], msg.gravity[2]);
  if (msg.request == mato_msg_SIM_SET_GRAVITY && !(g.allFinite() && g.norm() <= kMaxGravity))
    return fmt::format(
        "SimControl.gravity = ({}, {}, {}): its magnitude must be finite and at most {} m/s^2",
        g.x(), g.y(), g.z(), kMaxGravity);
  if (msg.request == mato_msg_SIM_RESET &&
      !(msg.drop_height >= 0.0 && msg.drop_height <= kMaxDropHeight))
    return fmt::format("SimControl.drop_height = {} m: must be in [0, {}] m", msg.drop_height,
                       kMaxDropHeight);
  return std::nullopt;
}

OperatorRequest request_of(ControlRequest signal) {
  OperatorRequest r;
  switch (signal) {
    case ControlRequest::Reset: r.action = OperatorAction::Reset; return r;
    case ControlRequest::TogglePause: r.action = OperatorAction::TogglePause; return r;
    case ControlRequest::None: break;
  }
  fail("no operator request in ControlRequest::None");
}

mato_msg_SimRequest to_msg(OperatorAction action, bool paused_after) {
  switch (action) {
    case OperatorAction::Reset: return mato_msg_SIM_RESET;
    case OperatorAction::Pause: return mato_msg_SIM_PAUSE;
    case OperatorAction::Resume: return mato_msg_SIM_RESUME;
    case OperatorAction::TogglePause:
      return paused_after ? mato_msg_SIM_PAUSE : mato_msg_SIM_RESUME;
    case OperatorAction::Step: return mato_msg_SIM_STEP;
    case OperatorAction::SetGravity: return mato_msg_SIM_SET_GRAVITY;
  }
  return mato_msg_SIM_RESET;
}

const char* to_string(OperatorAction action) {
  switch (action) {
    case OperatorAction::Reset: return "reset";
    case OperatorAction::Pause: return "pause";
    case OperatorAction::Resume: return "resume";
    case OperatorAction::TogglePause: return "pause toggle";
    case OperatorAction::Step: return "step";
    case OperatorAction::SetGravity: return "set gravity";
  }
  return "?";
}

}  // namespace mato::sim_service
