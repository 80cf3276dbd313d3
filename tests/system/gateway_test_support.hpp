#pragma once
// Shared by the mato-gateway system tests: where the binary is.
#include <string>

#include "system_test_env.hpp"

namespace mato::test {

inline std::string gateway_executable() { return MATO_GATEWAY_EXECUTABLE; }

}  // namespace mato::test
