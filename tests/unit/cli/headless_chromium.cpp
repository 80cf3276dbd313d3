#include "headless_chromium.hpp"

#include <stdlib.h>

#include <filesystem>
#include <sstream>

#include "cli_runner.hpp"

namespace mato::test {
namespace {

ChromiumRun run(const std::string& what, const std::string& url, int width, int height) {
  char profile[] = "/tmp/mato_chromium.XXXXXX";
  if (::mkdtemp(profile) == nullptr) return {};
  const std::string flags =
      "--headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync --hide-scrollbars "
      "--disable-dev-shm-usage "  // containers often give /dev/shm 64 MB, too little for the
                                  // renderer
      "--enable-logging=stderr --v=0 --virtual-time-budget=2000 --user-data-dir=" +
      std::string(profile) + " --window-size=" + std::to_string(width) + "," +
      std::to_string(height) + " " + what + " '" + url + "'";
  const CliResult r = run_executable("timeout 90 " + chromium_path(), flags);
  std::filesystem::remove_all(profile);
  return {r.status, r.out, r.err};
}

}  // namespace

std::string chromium_path() { return MATO_CHROMIUM; }

ChromiumRun chromium_screenshot(const std::string& url, const std::string& png, int width,
                                int height) {
  return run("--screenshot=" + png, url, width, height);
}

ChromiumRun chromium_dump_dom(const std::string& url, int width, int height) {
  return run("--dump-dom", url, width, height);
}

std::vector<std::string> page_errors(const std::string& log) {
  std::vector<std::string> errors;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    const bool console = line.find(":CONSOLE") != std::string::npos;
    if (!console && line.find("Uncaught") == std::string::npos) continue;
    if (console && line.find("\"[.WebGL-") != std::string::npos &&
        line.find("GL Driver Message") != std::string::npos)
      continue;
    errors.push_back(line);
  }
  return errors;
}

}  // namespace mato::test
