#pragma once
// What an operator can ask of the running simulator, whichever way it came: a sample of the
// mato/sim_control topic, or one of the signals of control_signals.hpp (reset, pause toggle).
#include <cstdint>
#include <optional>
#include <string>

#include "control_signals.hpp"
#include "mato/core/types.hpp"
#include "mato/dds/messages.hpp"
#include "mato/dds/validate.hpp"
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

// Bounds on a SimControl's numbers, beyond what dds::validate checks (finite, >= 0). ODE aborts
// the process on a gravity of 1e300 (an assertion in its solver); 100 m/s^2 (about 10 g) is
// far beyond any experiment with a legged robot and well inside what ODE integrates. A drop
// from more than 10 m is an operator's typo (1e300 m puts the body where ODE's collision space
// overflows). Step counts are bounded where they are carried out (kMaxStepsPerRequest).
inline constexpr double kMaxGravity = dds::kMaxGravity;  // m/s^2, magnitude (SimStatus's range too)
inline constexpr double kMaxDropHeight = 10.0;           // m
// The first number of `msg` outside its range, naming the field and the range; nullopt if none.
std::optional<std::string> out_of_range(const mato_msg_SimControl& msg);

// From a SimControl sample that passed dds::validate and out_of_range. `configured` is the drop
// height of the spawn mato-sim started with (used when an air spawn asks for drop height 0).
OperatorRequest request_of(const mato_msg_SimControl& msg, double configured_drop_height);
// From a signal (ControlRequest::None is not a request: it throws).
OperatorRequest request_of(ControlRequest signal);

// The SimRequest of SimStatus.last_control_request; TogglePause reports what it did.
mato_msg_SimRequest to_msg(OperatorAction action, bool paused_after);
const char* to_string(OperatorAction action);

}  // namespace mato::sim_service
