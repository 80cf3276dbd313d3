// ExecutionRequest.
#include "validator.hpp"

namespace mato::dds {

using detail::Validator;

std::optional<std::string> validate(const mato_msg_ExecutionRequest& msg) {
  Validator v("ExecutionRequest");
  detail::check_header(v, msg.header);
  v.enumerator("command", msg.command, mato_msg_EXECUTION_ABORT);
  v.terminated("source", msg.source);
  return std::move(v).result();
}

}  // namespace mato::dds
