#pragma once
// The Eigen reference types of mato::ocp's interfaces, by their short names in mato::wholebody,
// which implements those interfaces throughout.
#include "mato/ocp/state.hpp"

namespace mato::wholebody {

using ocp::ConstVecRef;
using ocp::MatRef;
using ocp::VecRef;

}  // namespace mato::wholebody
