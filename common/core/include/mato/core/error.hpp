#pragma once
// One error type for everything mato reports to a user: the message names what is wrong
// (file and line, field, element) so that it can be acted on without a debugger.
#include <stdexcept>
#include <string>

#include <spdlog/fmt/fmt.h>

namespace mato {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <typename... Args>
[[noreturn]] void fail(fmt::format_string<Args...> format, Args&&... args) {
  throw Error(fmt::format(format, std::forward<Args>(args)...));
}

// Throws mato::Error with the message unless the condition holds.
template <typename... Args>
void ensure(bool condition, fmt::format_string<Args...> format, Args&&... args) {
  if (!condition) fail(format, std::forward<Args>(args)...);
}

// Returns "context: message" for errors re-thrown with more context.
std::string with_context(const std::string& context, const std::exception& e);

}  // namespace mato
