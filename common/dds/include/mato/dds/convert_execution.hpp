#pragma once
// ExecutionRequest samples (idl/mato/msg/execution.idl) <-> a plain struct.
#include <cstdint>
#include <string>

#include "mato/dds/messages.hpp"

namespace mato::dds {

enum class ExecutionCommand { Start, Abort };

struct ExecutionRequestData {
  ExecutionCommand command = ExecutionCommand::Start;
  std::uint64_t plan_id = 0;  // 0: whichever plan is waiting (start) or running (abort)
  std::string source;
};

const char* to_string(ExecutionCommand command);

// to_msg throws mato::Error when the source does not fit the message (63 characters).
mato_msg_ExecutionRequest to_msg(const ExecutionRequestData& request);
// Validate first; a bad sample throws mato::Error naming the field.
ExecutionRequestData from_msg(const mato_msg_ExecutionRequest& msg);

}  // namespace mato::dds
