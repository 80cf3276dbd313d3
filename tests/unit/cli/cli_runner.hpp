#pragma once
// Runs the `mato` binary as a user would: arguments, stdin text in; stdout, stderr, status out.
#include <string>
#include <vector>

namespace mato::test {

struct CliResult {
  int status = -1;
  std::string out;
  std::string err;
  std::vector<std::string> out_lines() const;
};

CliResult run_mato(const std::string& arguments, const std::string& stdin_text = "");
// The same for any executable (a service's --version, say).
CliResult run_executable(const std::string& executable, const std::string& arguments,
                         const std::string& stdin_text = "");

// The whole file ("" when it cannot be read).
std::string read_file(const std::string& path);

// Writes `text` to a fresh file under the system temp directory and returns its path.
std::string write_temp_file(const std::string& stem, const std::string& text,
                            const std::string& suffix = ".tmp");

}  // namespace mato::test
