#pragma once
// Debian's chromium, headless, as the `mato view` browser test and docs/cli.md's screenshot
// command run it: a fresh profile per run, no network services, software WebGL (SwiftShader,
// opted into with --enable-unsafe-swiftshader since Chromium no longer falls back to it
// silently), the browser's log on stderr, where console messages appear as ":CONSOLE" lines.
#include <string>
#include <vector>

namespace mato::test {

struct ChromiumRun {
  int status = -1;
  std::string out;  // --dump-dom: the page's DOM after the virtual time budget
  std::string log;  // stderr
};

// The chromium found when the build was configured; empty when there was none.
std::string chromium_path();

ChromiumRun chromium_screenshot(const std::string& url, const std::string& png, int width,
                                int height);
ChromiumRun chromium_dump_dom(const std::string& url, int width, int height);

// Console messages and uncaught exceptions of the page in a run's log, except the GPU driver's
// performance notes ("[.WebGL-...] GL Driver Message ... GPU stall due to ReadPixels", which the
// screenshot itself causes).
std::vector<std::string> page_errors(const std::string& log);

}  // namespace mato::test
