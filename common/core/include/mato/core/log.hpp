#pragma once
// Logging setup for processes. Libraries log through spdlog's default logger and never
// configure it; a service calls setup_logging once in main.
#include <string>

namespace mato {

// level: trace, debug, info, warn, error, off. Logs go to stderr (journald captures them).
void setup_logging(const std::string& process_name, const std::string& level = "info");

}  // namespace mato
