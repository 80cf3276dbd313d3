#include "mato/dds/convert_execution.hpp"

#include "mato/dds/sample.hpp"
#include "mato/dds/validate.hpp"

namespace mato::dds {

const char* to_string(ExecutionCommand command) {
  return command == ExecutionCommand::Start ? "start" : "abort";
}

mato_msg_ExecutionRequest to_msg(const ExecutionRequestData& request) {
  mato_msg_ExecutionRequest msg{};
  msg.command = request.command == ExecutionCommand::Start ? mato_msg_EXECUTION_START
                                                           : mato_msg_EXECUTION_ABORT;
  msg.plan_id = request.plan_id;
  assign(msg.source, request.source, "ExecutionRequest.source");
  return msg;
}

ExecutionRequestData from_msg(const mato_msg_ExecutionRequest& msg) {
  ensure_valid(msg);
  ExecutionRequestData request;
  request.command =
      msg.command == mato_msg_EXECUTION_START ? ExecutionCommand::Start : ExecutionCommand::Abort;
  request.plan_id = msg.plan_id;
  request.source = std::string(text_of(msg.source));
  return request;
}

}  // namespace mato::dds
