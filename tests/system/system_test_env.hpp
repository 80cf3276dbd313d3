#pragma once
// Shared by the system tests: where the peer executable is, and reading its report lines.
#include <map>
#include <sstream>
#include <string>

#include "child_process.hpp"

namespace mato::test {

inline constexpr Nanoseconds kSecond = 1'000'000'000;

inline std::string peer_executable() { return MATO_PEER_EXECUTABLE; }

// "word value word value ..." after a leading tag -> {word: value}.
inline std::map<std::string, std::string> fields_of(const std::string& line) {
  std::istringstream in(line);
  std::string tag, key, value;
  in >> tag;
  std::map<std::string, std::string> fields{{"", tag}};
  while (in >> key >> value) fields[key] = value;
  return fields;
}

}  // namespace mato::test
