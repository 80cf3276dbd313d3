#pragma once
// What the tests of plan execution on mato-mpc share: one state directory for every mato-mpc
// they start (the executed-plan record survives from one to the next), the lock-step config,
// and start requests.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "mato/dds/convert_execution.hpp"
#include "mato/dds/dds.hpp"

namespace mato::test {

// A fresh directory, set as STATE_DIRECTORY for every child started while it lives (ChildProcess
// then gives none its own); the variable is unset and the directory removed at the end.
class SharedStateDirectory {
 public:
  explicit SharedStateDirectory(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
    ::setenv("STATE_DIRECTORY", path_.c_str(), 1);
  }
  ~SharedStateDirectory() {
    ::unsetenv("STATE_DIRECTORY");
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  SharedStateDirectory(const SharedStateDirectory&) = delete;
  SharedStateDirectory& operator=(const SharedStateDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// mato-mpc for the mini cheetah on the lock-step clock at 500 Hz, plans started only on request,
// start checks `health` ("sim", "gateway", "none"); written to <binary dir>/<name>.yaml.
inline std::string write_execution_config(const std::string& name, const std::string& health) {
  const std::string path = std::string(MATO_BINARY_DIR) + "/" + name + ".yaml";
  std::ofstream out(path);
  out << "robot: " << MATO_DEPLOY_DIR << "/robots/mini_cheetah.yaml\n"
      << "loop: {rate_hz: 500, clock: lockstep, fifo_priority: 0, lock_memory: false}\n"
      << "start_checks: {health: " << health << "}\n"
      << "status_rate_hz: 50\n"
      << "control:\n  supervisor: {ramp_time: 0.5, settle_time: 0.2, auto_start: false}\n";
  return path;
}

inline void request_start(dds::Writer<mato_msg_ExecutionRequest>& requests, std::uint64_t id,
                          const std::string& source) {
  mato_msg_ExecutionRequest r =
      dds::to_msg(dds::ExecutionRequestData{dds::ExecutionCommand::Start, id, source});
  requests.publish(r);
}

}  // namespace mato::test
