#include "mato/core/error.hpp"

namespace mato {

std::string with_context(const std::string& context, const std::exception& e) {
  // Appended piecewise: g++ 12 reports a false -Wrestrict on `context + ": " + what`.
  std::string message = context;
  message.append(": ").append(e.what());
  return message;
}

}  // namespace mato
