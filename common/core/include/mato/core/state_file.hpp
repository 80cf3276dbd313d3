#pragma once
// Small state that must survive a restart (the gateway's e-stop latch, the plan ids mato-mpc
// has executed): a text file of one record per line under a header line naming its kind.
// Written atomically (a temporary file beside it, fsynced, renamed over it, directory
// fsynced), so a crash leaves the old or the new file, never half of one. Every step must
// succeed, the directory's fsync included: only then is the new file durable (a plan id
// recorded as executed must survive a power cut before the robot moves).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mato {

struct StateFileContents {
  bool exists = false;
  std::vector<std::string> records;  // the lines after the header
  // Set when the file exists but cannot be read, or its header is not `kind`: the caller
  // must then act as if the worst were recorded (fail safe).
  std::optional<std::string> problem;
};

// Reads the file written by write_state_file with the same `kind`. A missing file is
// {exists: false} with no problem.
StateFileContents read_state_file(const std::filesystem::path& path, const std::string& kind);

// How a written file and then its directory are made durable: ::fsync(fd) unless a caller
// passes another (tests pass one that fails, as a full or failing disk would); 0 or -1 with
// errno set, as ::fsync.
using FileSync = std::function<int(int fd)>;

// Replaces the file by the header `kind` and `records` (each without line breaks: control
// characters are written as '?'). Throws mato::Error naming the file and the failing step
// (the directory's fsync after the rename included: the file is then replaced, but may not
// survive a crash).
void write_state_file(const std::filesystem::path& path, const std::string& kind,
                      const std::vector<std::string>& records, const FileSync& sync = {});

// `text` with every control character replaced by '?', as write_state_file stores it.
std::string state_record_text(std::string text);

}  // namespace mato
