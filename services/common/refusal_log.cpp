#include "refusal_log.hpp"

#include <spdlog/spdlog.h>

namespace mato::planning {

bool RefusalLog::refused(const std::string& why, Nanoseconds now) {
  if (now < next_line_) {
    ++left_out_;
    return false;
  }
  if (left_out_ > 0)
    spdlog::warn("{}: {} (and {} more samples refused since the last such line)", service_, why,
                 left_out_);
  else spdlog::warn("{}: {}", service_, why);
  left_out_ = 0;
  next_line_ = now + 1'000'000'000;
  return true;
}

}  // namespace mato::planning
