#include "cli_runner.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mato::test {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<std::string> CliResult::out_lines() const {
  std::vector<std::string> lines;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

std::string write_temp_file(const std::string& stem, const std::string& text,
                            const std::string& suffix) {
  static int counter = 0;
  const auto path =
      std::filesystem::temp_directory_path() /
      (stem + "." + std::to_string(::getpid()) + "." + std::to_string(counter++) + suffix);
  std::ofstream(path) << text;
  return path.string();
}

CliResult run_mato(const std::string& arguments, const std::string& stdin_text) {
  return run_executable(MATO_CLI_EXE, arguments, stdin_text);
}

CliResult run_executable(const std::string& executable, const std::string& arguments,
                         const std::string& stdin_text) {
  const std::string in = write_temp_file("mato_cli_in", stdin_text);
  const std::string out = write_temp_file("mato_cli_out", "");
  const std::string err = write_temp_file("mato_cli_err", "");
  const std::string command = executable + " " + arguments + " <" + in + " >" + out + " 2>" + err;
  const int raw = std::system(command.c_str());
  if (raw == -1) throw std::runtime_error("cannot run " + command);
  CliResult result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = read_file(out);
  result.err = read_file(err);
  for (const auto& path : {in, out, err}) std::filesystem::remove(path);
  return result;
}

}  // namespace mato::test
