#pragma once
// What `--version` prints for every mato binary, and what a report says it was made with: the
// CMake project version, the git commit of the source tree and the build type, written into a
// generated source at build time (cmake/MatoVersionInfo.cmake).
#include <string>
#include <string_view>

namespace mato::service {

struct VersionInfo {
  std::string_view version;     // CMake project(VERSION), e.g. "0.1.0"
  std::string_view commit;      // 12-digit git commit, "-dirty" appended when the tree differed;
                                // "unknown" without git
  std::string_view build_type;  // CMAKE_BUILD_TYPE, e.g. "Release"
};

VersionInfo version_info();

// "<process> 0.1.0 (commit 3bd5fbc1a2b3, Release)"
std::string version_line(const std::string& process);

}  // namespace mato::service
