#include "mato/control/executed_plans.hpp"

#include <charconv>
#include <vector>

#include <spdlog/fmt/fmt.h>

#include "mato/core/error.hpp"
#include "mato/core/state_file.hpp"

namespace mato::control {

ExecutedPlans::ExecutedPlans(std::filesystem::path path, FileSync sync)
    : path_(std::move(path)), sync_(std::move(sync)) {
  const StateFileContents contents = read_state_file(path_, kKind);
  if (contents.problem) {
    problem_ = *contents.problem;
    return;
  }
  for (std::size_t i = 0; i < contents.records.size(); ++i) {
    const std::string& line = contents.records[i];
    std::uint64_t id = 0;
    const auto [end, ec] = std::from_chars(line.data(), line.data() + line.size(), id);
    if (ec != std::errc() || end != line.data() + line.size()) {
      problem_ = fmt::format("{}: line {}: '{}' is not a plan id", path_.string(), i + 2, line);
      return;
    }
    ids_.insert(id);
  }
}

std::string ExecutedPlans::record(std::uint64_t id) {
  if (!problem_.empty()) return "the executed-plan record is unreadable (" + problem_ + ")";
  if (contains(id))
    return fmt::format("plan {} was already executed (record {})", id, path_.string());
  std::vector<std::string> lines;
  lines.reserve(ids_.size() + 1);
  for (const std::uint64_t known : ids_) lines.push_back(std::to_string(known));
  lines.push_back(std::to_string(id));
  try {
    write_state_file(path_, kKind, lines, sync_);
  } catch (const Error& e) {
    return std::string("the executed-plan record cannot be written: ") + e.what();
  }
  ids_.insert(id);
  return {};
}

}  // namespace mato::control
