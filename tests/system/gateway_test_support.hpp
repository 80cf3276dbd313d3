#pragma once
// Shared by the mato-gateway system tests: where the binary is, and GatewayStatus parsing.
#include <map>
#include <sstream>
#include <string>

#include "system_test_env.hpp"

namespace mato::test {

inline std::string gateway_executable() { return MATO_GATEWAY_EXECUTABLE; }

// GatewayStatus.message "key=value key=value ..." -> {key: value} (words without '=' skipped).
inline std::map<std::string, std::string> status_fields(const std::string& message) {
  std::map<std::string, std::string> fields;
  std::istringstream in(message);
  std::string word;
  while (in >> word) {
    const auto eq = word.find('=');
    if (eq != std::string::npos) fields[word.substr(0, eq)] = word.substr(eq + 1);
  }
  return fields;
}

}  // namespace mato::test
