#pragma once
// mato-mpc's StartGate (mato/control/start_gate.hpp): what the process knows and the supervisor
// does not. The DDS thread reports the e-stop and the latest GatewayStatus or SimStatus; the
// control loop asks admit() at the moment a plan would start, which also records the plan id as
// executed (control::ExecutedPlans) so that it never starts again, not even after a restart.
#include <atomic>
#include <cstdint>
#include <string>

#include "mato/control/executed_plans.hpp"
#include "mato/control/start_gate.hpp"
#include "mato/dds/messages.hpp"
#include "service_config.hpp"

namespace mato::mpc_service {

class StartConditions final : public control::StartGate {
 public:
  StartConditions(HealthSource health, double health_timeout, control::ExecutedPlans executed);

  // DDS thread.
  void set_estop(bool engaged) { estop_.store(engaged); }
  void on_status(const mato_msg_GatewayStatus& status);
  void on_status(const mato_msg_SimStatus& status);

  // Control loop.
  bool admit(const control::Plan& plan, char* why, std::size_t size) override;
  const control::ExecutedPlans& executed() const { return executed_; }

 private:
  // Why the latest status is not healthy, as a code the loop turns into words (no strings
  // shared between the threads).
  enum class Verdict : int {
    Healthy,
    Stopped,
    NotArmed,
    NotRunning,
    Faults,
    EStopped,
    Paused,
    DrivesNotCommanded
  };
  void store(Verdict verdict, std::uint32_t detail);

  HealthSource health_;
  double health_timeout_;
  control::ExecutedPlans executed_;
  std::atomic<bool> estop_{false};
  std::atomic<int> verdict_{static_cast<int>(Verdict::Healthy)};
  std::atomic<std::uint32_t> detail_{0};       // the mode, the fault bits or the drives
  std::atomic<std::int64_t> status_time_{-1};  // monotonic ns of the latest status, -1: none yet
};

}  // namespace mato::mpc_service
