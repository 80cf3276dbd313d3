#pragma once
// `mato-gateway encode` and `mato-gateway decode`: the exact SPI bytes for bench work with a
// logic analyzer (docs/gateway.md). Line-oriented: each bad line is reported on `err` naming
// the line and the field, the rest are still processed, and the return value is the exit
// status (0 if every line was good, 1 otherwise).
#include <iosfwd>

#include "mato/hardware/spine_conversion.hpp"

namespace mato::gateway {

// One JSON JointCommand per line ({"q_des", "qd_des", "kp", "kd", "tau_ff"}: 12 numbers each in
// the order FR, FL, HR, HL x abad, hip, knee; "flags": 4 integers) -> "board0 <hex>" and
// "board1 <hex>" lines, the 132 bytes each board receives.
int run_encode(std::istream& in, std::ostream& out, std::ostream& err,
               const hardware::SpineConversion& conversion);

// "board0 <hex>" / "board1 <hex>" reply lines (132 bytes as received, or the 60-byte reply
// alone) -> one JSON line {"q", "qd", "flags"} per pair, or a checksum error naming the board,
// the received and the computed checksum.
int run_decode(std::istream& in, std::ostream& out, std::ostream& err,
               const hardware::SpineConversion& conversion);

}  // namespace mato::gateway
