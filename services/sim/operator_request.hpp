#pragma once
// What an operator can ask of the running simulator, whichever way it came: a sample of the
// mato/sim_control topic, or one of the signals of control_signals.hpp (reset, pause toggle).
#include <cstdint>
#include <optional>
#include <string>

#include "control_signals.hpp"
#include "mato/core/types.hpp"
#include "mato/dds/messages.hpp"
#include "mato/sim/spawn.hpp"

namespace mato::sim_service {

enum class OperatorAction { Reset, Pause, Resume, TogglePause, Step, SetGravity };

struct OperatorRequest {
  OperatorAction action = OperatorAction::Reset;
  std::optional<sim::SpawnOptions> spawn;  // Reset: nullopt = the spawn mato-sim started with
  std::uint32_t steps = 0;                 // Step
  Vec3 gravity = Vec3::Zero();             // SetGravity
  std::optional<std::uint64_t> seq;        // header.seq of the SimControl; none for a signal
  const char* origin = "signal";           // for logs: "signal" or "sim_control"
};

// From a SimControl sample that passed dds::validate. `configured` is the drop height of the
// spawn mato-sim started with (used when an air spawn asks for drop height 0).
OperatorRequest request_of(const mato_msg_SimControl& msg, double configured_drop_height);
// From a signal (ControlRequest::None is not a request: it throws).
OperatorRequest request_of(ControlRequest signal);

// The SimRequest of SimStatus.last_control_request; TogglePause reports what it did.
mato_msg_SimRequest to_msg(OperatorAction action, bool paused_after);
const char* to_string(OperatorAction action);

}  // namespace mato::sim_service
