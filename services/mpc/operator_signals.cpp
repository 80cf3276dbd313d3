#include "operator_signals.hpp"

namespace mato::mpc_service {

OperatorRequest OperatorSignals::poll() {
  switch (signals_.poll()) {
    case service::UserSignal::Usr1: return OperatorRequest::Start;
    case service::UserSignal::Usr2: return OperatorRequest::Abort;
    case service::UserSignal::None: break;
  }
  return OperatorRequest::None;
}

}  // namespace mato::mpc_service
