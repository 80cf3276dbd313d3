#pragma once
// Shared by the DDS Security tests: a security directory made by the real
// `deploy/security/init.sh` (once per test binary), a second one from another CA (an
// attacker's self-made identities), and child processes started as a given identity.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "mato/dds/dds.hpp"

namespace mato::test::security {

// Who a participant is: nobody (no security at all), an identity of our CA, or one the
// attacker made with a CA of its own.
struct As {
  enum Kind { Unauthenticated, Trusted, Rogue } kind;
  std::string identity;
};
inline As nobody() { return {As::Unauthenticated, ""}; }
inline As trusted(const std::string& identity) { return {As::Trusted, identity}; }
inline As rogue(const std::string& identity) { return {As::Rogue, identity}; }

inline std::filesystem::path work_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d =
        std::filesystem::path(MATO_BINARY_DIR) / "security_test" / std::to_string(::getpid());
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    for (const char* which : {"trusted", "rogue"}) {
      const std::string command = std::string(MATO_DEPLOY_DIR) + "/security/init.sh " +
                                  (d / which).string() +
                                  " --operator operator --days 2 2>/dev/null";
      if (std::system(command.c_str()) != 0)
        throw std::runtime_error("security init failed: " + command);
    }
    return d;
  }();
  return dir;
}
inline std::filesystem::path trusted_dir() { return work_dir() / "trusted"; }
inline std::filesystem::path rogue_dir() { return work_dir() / "rogue"; }

// The environment assignments that make a child process `who`.
inline std::vector<std::string> environment_of(const As& who) {
  switch (who.kind) {
    case As::Unauthenticated: return {"MATO_DDS_SECURITY=", "MATO_DDS_IDENTITY="};
    case As::Trusted:
      return {"MATO_DDS_SECURITY=" + trusted_dir().string(), "MATO_DDS_IDENTITY=" + who.identity};
    case As::Rogue:
      return {"MATO_DDS_SECURITY=" + rogue_dir().string(), "MATO_DDS_IDENTITY=" + who.identity};
  }
  return {};
}

// In-process participants of the test itself (an operator watching status).
inline dds::DomainConfig domain_as(const As& who) {
  dds::DomainConfig config = dds::DomainConfig::from_environment();
  config.security.reset();
  if (who.kind == As::Trusted)
    config.security = dds::SecurityConfig::from_directory(trusted_dir(), who.identity);
  if (who.kind == As::Rogue)
    config.security = dds::SecurityConfig::from_directory(rogue_dir(), who.identity);
  return config;
}

// `executable args` run as `who`, its stderr written to `log` (Cyclone's messages), and with
// `Output::Log` its stdout too (a service's own log). exec keeps the pid, so ChildProcess still
// owns the process.
enum class Output { Pipe, Log };
inline std::unique_ptr<ChildProcess> start_as(const As& who, const std::filesystem::path& log,
                                              const std::string& executable,
                                              const std::vector<std::string>& args,
                                              Output output = Output::Pipe) {
  const char* script = output == Output::Log ? "log=$1; shift; exec \"$@\" >\"$log\" 2>&1"
                                             : "log=$1; shift; exec \"$@\" 2>\"$log\"";
  std::vector<std::string> all{"-c", script, "sh", log.string(), "env"};
  for (const std::string& assignment : environment_of(who)) all.push_back(assignment);
  all.push_back(executable);
  all.insert(all.end(), args.begin(), args.end());
  return std::make_unique<ChildProcess>("/bin/sh", all);
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The security client's report: its lines until it exits (or `timeout`), and its stderr.
struct ClientReport {
  std::vector<std::string> lines;
  std::string log;
  bool refused() const {
    for (const auto& l : lines)
      if (l.rfind("refused", 0) == 0) return true;
    return false;
  }
  std::string refusal() const {
    for (const auto& l : lines)
      if (l.rfind("refused", 0) == 0) return l;
    return "";
  }
  // Readers its writer matched; -1 when it never got that far.
  int matched() const {
    for (const auto& l : lines)
      if (l.rfind("matched ", 0) == 0) return std::stoi(l.substr(8));
    return -1;
  }
  std::string text() const {
    std::string t;
    for (const auto& l : lines) t += l + "; ";
    return t;
  }
};

inline ClientReport run_client(const As& who, const std::vector<std::string>& args,
                               Nanoseconds timeout) {
  const std::filesystem::path log = work_dir() / "client.log";
  auto client = start_as(who, log, MATO_SECURITY_CLIENT_EXECUTABLE, args);
  ClientReport report;
  const Nanoseconds end = monotonic_ns() + timeout;
  while (monotonic_ns() < end) {
    auto line = client->read_line(end - monotonic_ns());
    if (!line) break;
    report.lines.push_back(*line);
  }
  client->wait_exit(5'000'000'000);
  report.log = read_text(log);
  return report;
}

}  // namespace mato::test::security
