#include "status_lines.hpp"

#include <cstdint>
#include <string_view>

#include <spdlog/fmt/fmt.h>

#include "mato/dds/sample.hpp"

namespace mato::cli {
namespace {

template <std::size_t N> const char* name_of(unsigned value, const char* const (&names)[N]) {
  return value < N ? names[value] : "?";
}

// The status's intruder fields (dds::IntruderWatch): nothing while there are none, else how
// many and the newest in words.
std::string intruders_of(std::uint64_t count, std::string_view newest) {
  if (count == 0) return "";
  return fmt::format(" | {} intruder{}, newest: {}", count, count == 1 ? "" : "s", newest);
}

}  // namespace

std::string status_line(const mato_msg_GatewayStatus& s) {
  static const char* const modes[] = {"disabled", "running", "damping", "estopped", "fault"};
  return fmt::format("mato-gateway  {}{}, {}: {}{}", name_of(s.mode, modes),
                     s.stopped ? " (stopped)" : "", s.armed ? "armed" : "NOT ARMED",
                     dds::text_of(s.message), intruders_of(s.intruders, dds::text_of(s.intruder)));
}

std::string status_line(const mato_msg_ControllerStatus& s) {
  static const char* const modes[] = {"idle", "standing", "tracking", "damping", "fault"};
  return fmt::format("mato-mpc      {}, plan {}: {}{}", name_of(s.mode, modes), s.plan_id,
                     dds::text_of(s.message), intruders_of(s.intruders, dds::text_of(s.intruder)));
}

std::string status_line(const mato_msg_SimStatus& s) {
  static const char* const drives[] = {"command", "damping", "off"};
  return fmt::format("mato-sim      drives {}{}{}, t = {:.3f} s: {}", name_of(s.drives, drives),
                     s.estopped ? ", E-STOPPED" : "", s.paused ? ", paused" : "",
                     1e-9 * static_cast<double>(s.sim_time_ns), dds::text_of(s.message));
}

std::string status_line(const mato_msg_PlannerStatus& s) {
  static const char* const states[] = {"serving", "stopping"};
  return fmt::format("mato-cen      {} {}: {} queued, {} running, {} finished",
                     dds::text_of(s.planner), name_of(s.state, states), s.queued, s.running,
                     s.finished);
}

std::string status_line(const mato_msg_WorkerStatus& s) {
  static const char* const states[] = {"idle", "busy", "stopping"};
  std::string line =
      fmt::format("mato-wbd      {} {}", dds::text_of(s.worker), name_of(s.state, states));
  if (s.state == mato_msg_WORKER_BUSY)
    line += fmt::format(" (plan {}, iteration {})", s.plan_id, s.iteration);
  return line + fmt::format(", {} solved", s.solved);
}

}  // namespace mato::cli
