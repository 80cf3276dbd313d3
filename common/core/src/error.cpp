#include "mato/core/error.hpp"

namespace mato {

std::string with_context(const std::string& context, const std::exception& e) {
  return context + ": " + e.what();
}

}  // namespace mato
