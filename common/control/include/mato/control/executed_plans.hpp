#pragma once
// The plan ids a controller has executed, persisted (mato/core/state_file.hpp) so that a
// restarted mato-mpc never starts one of them again, even when the latched Trajectory reaches it
// once more. Fail safe: a record that exists but cannot be read refuses every start; a plan is
// recorded before it starts, and a record that cannot be written durably (its directory's fsync
// included) refuses the start.
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>

#include "mato/core/state_file.hpp"

namespace mato::control {

class ExecutedPlans {
 public:
  // `sync` makes the record durable (::fsync by default; mato/core/state_file.hpp).
  explicit ExecutedPlans(std::filesystem::path path, FileSync sync = {});

  // Empty if `id` may start (it has been recorded, durably), else why not.
  std::string record(std::uint64_t id);
  bool contains(std::uint64_t id) const { return ids_.count(id) != 0; }
  // Why the record could not be read at start ("" if it could); while set, no plan starts.
  const std::string& problem() const { return problem_; }
  const std::filesystem::path& path() const { return path_; }
  std::size_t size() const { return ids_.size(); }

  static constexpr const char* kKind = "mato executed plan ids v1";

 private:
  std::filesystem::path path_;
  std::set<std::uint64_t> ids_;
  std::string problem_;
  FileSync sync_;
};

}  // namespace mato::control
