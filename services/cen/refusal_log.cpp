#include "refusal_log.hpp"

#include <spdlog/spdlog.h>

namespace mato::cen_service {

bool RefusalLog::refused(const std::string& why, Nanoseconds now) {
  if (now < next_line_) {
    ++left_out_;
    return false;
  }
  if (left_out_ > 0) spdlog::warn("mato-cen: {} (and {} more samples refused since the last such line)", why, left_out_);
  else spdlog::warn("mato-cen: {}", why);
  left_out_ = 0;
  next_line_ = now + 1'000'000'000;
  return true;
}

}  // namespace mato::cen_service
