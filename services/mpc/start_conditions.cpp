#include "start_conditions.hpp"

#include <cstdio>

#include "mato/control/plan.hpp"
#include "mato/core/clock.hpp"

namespace mato::mpc_service {
namespace {

// The faults that make a gateway unfit for a start (bits of GatewayStatus.faults).
constexpr std::uint32_t kUnhealthyFaults =
    mato_msg_GATEWAY_FAULT_COMMAND_TIMEOUT | mato_msg_GATEWAY_FAULT_ESTOP |
    mato_msg_GATEWAY_FAULT_ORIENTATION | mato_msg_GATEWAY_FAULT_NO_JOINT_STATE |
    mato_msg_GATEWAY_FAULT_NO_ORIENTATION | mato_msg_GATEWAY_FAULT_NOT_ARMED;

const char* gateway_mode_name(std::uint32_t mode) {
  static const char* const names[] = {"disabled", "running", "damping", "estopped", "fault"};
  return mode < 5 ? names[mode] : "?";
}

}  // namespace

StartConditions::StartConditions(HealthSource health, double health_timeout,
                                 control::ExecutedPlans executed)
    : health_(health), health_timeout_(health_timeout), executed_(std::move(executed)) {}

void StartConditions::store(Verdict verdict, std::uint32_t detail) {
  detail_.store(detail);
  verdict_.store(static_cast<int>(verdict));
  status_time_.store(monotonic_ns());
}

void StartConditions::on_status(const mato_msg_GatewayStatus& s) {
  if (health_ != HealthSource::Gateway) return;
  if (s.stopped) return store(Verdict::Stopped, 0);
  if (!s.armed) return store(Verdict::NotArmed, 0);
  if (s.mode != mato_msg_GATEWAY_RUNNING)
    return store(Verdict::NotRunning, static_cast<std::uint32_t>(s.mode));
  if ((s.faults & kUnhealthyFaults) != 0)
    return store(Verdict::Faults, s.faults & kUnhealthyFaults);
  store(Verdict::Healthy, 0);
}

void StartConditions::on_status(const mato_msg_SimStatus& s) {
  if (health_ != HealthSource::Sim) return;
  if (s.estopped) return store(Verdict::EStopped, 0);
  if (!s.armed) return store(Verdict::NotArmed, 0);
  if (s.paused) return store(Verdict::Paused, 0);
  if (s.drives != mato_msg_SIM_DRIVES_COMMAND)
    return store(Verdict::DrivesNotCommanded, static_cast<std::uint32_t>(s.drives));
  store(Verdict::Healthy, 0);
}

bool StartConditions::admit(const control::Plan& plan, char* why, std::size_t size) {
  if (estop_.load()) {
    std::snprintf(why, size, "e-stop engaged");
    return false;
  }
  if (health_ != HealthSource::None) {
    const char* who = health_ == HealthSource::Gateway ? "gateway" : "mato-sim";
    const std::int64_t at = status_time_.load();
    if (at < 0) {
      std::snprintf(why, size, "no status from the %s (is it running on this domain?)", who);
      return false;
    }
    const double age = to_seconds(monotonic_ns() - at);
    if (age > health_timeout_) {
      std::snprintf(why, size, "the %s's status is %.1f s old (> %.1f s)", who, age,
                    health_timeout_);
      return false;
    }
    const std::uint32_t detail = detail_.load();
    switch (static_cast<Verdict>(verdict_.load())) {
      case Verdict::Healthy: break;
      case Verdict::Stopped: std::snprintf(why, size, "the gateway is stopping"); return false;
      case Verdict::NotArmed:
        std::snprintf(why, size, "the %s is not armed (mato arm)", who);
        return false;
      case Verdict::NotRunning:
        std::snprintf(why, size, "the gateway is %s, not running", gateway_mode_name(detail));
        return false;
      case Verdict::Faults: std::snprintf(why, size, "gateway faults 0x%x", detail); return false;
      case Verdict::EStopped: std::snprintf(why, size, "mato-sim is e-stopped"); return false;
      case Verdict::Paused: std::snprintf(why, size, "mato-sim is paused"); return false;
      case Verdict::DrivesNotCommanded:
        std::snprintf(why, size, "mato-sim's drives are %s",
                      detail == mato_msg_SIM_DRIVES_DAMPING ? "damping" : "off");
        return false;
    }
  }
  const std::string refused = executed_.record(plan.id());
  if (!refused.empty()) {
    std::snprintf(why, size, "%s", refused.c_str());
    return false;
  }
  return true;
}

}  // namespace mato::mpc_service
