#include "control_signals.hpp"

namespace mato::sim_service {

ControlRequest ControlSignals::poll() {
  switch (signals_.poll()) {
    case service::UserSignal::Usr1: return ControlRequest::Reset;
    case service::UserSignal::Usr2: return ControlRequest::TogglePause;
    case service::UserSignal::None: break;
  }
  return ControlRequest::None;
}

}  // namespace mato::sim_service
