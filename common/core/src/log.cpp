#include "mato/core/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "mato/core/error.hpp"

namespace mato {

void setup_logging(const std::string& process_name, const std::string& level) {
  auto logger = spdlog::stderr_color_mt(process_name);
  const auto parsed = spdlog::level::from_str(level);
  ensure(parsed != spdlog::level::off || level == "off", "unknown log level '{}'", level);
  logger->set_level(parsed);
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
  spdlog::set_default_logger(logger);
}

}  // namespace mato
