// DDS Security end to end (docs/dds.md, "Security"): the real services, secured with the files
// of the real `security init`, against participants that are nobody (no security), that prove
// an identity of another CA (self-made), that are trusted but lack the permission, and that have
// it. Only the last one gets through; the service's state says so (counters, PlanStatus), and
// the writers of the others never match a reader of the service.
#include <gtest/gtest.h>

#include <functional>
#include <thread>

#include "mato/dds/dds.hpp"
#include "security_support.hpp"
#include "system_test_env.hpp"

namespace mato::test::security {
namespace {

using namespace mato::dds;
constexpr Nanoseconds kClientTimeout = 30 * kSecond;
const std::string kDeploy = MATO_DEPLOY_DIR;

// The newest sample of a latched or periodic topic, read by a trusted operator.
template <typename T> class Watch {
 public:
  Watch(const Participant& participant, const TopicSpec<T>& topic) : reader_(participant, topic) {}
  // Waits until a sample satisfies `pred`; the newest one seen either way.
  std::optional<T> wait(const std::function<bool(const T&)>& pred, Nanoseconds timeout) {
    const Nanoseconds end = monotonic_ns() + timeout;
    do {
      reader_.wait_for_data(50'000'000);
      for (auto& r : reader_.take_valid(64)) {
        if (!r.meta.instance_alive) continue;
        latest_ = r.data.get();
        if (pred(*latest_)) return latest_;
      }
    } while (monotonic_ns() < end);
    return latest_;
  }
  std::optional<T> latest(Nanoseconds timeout) {
    return wait([](const T&) { return false; }, timeout);
  }

 private:
  Reader<T> reader_;
  std::optional<T> latest_;
};

// Cyclone logs a certificate that is not the CA's on the side that validates it: the service
// when the self-made participant started the handshake, the intruder otherwise (GUID order).
void expect_handshake_refused(const std::string& service_log, const std::string& intruder_log) {
  const std::string refused = "Certificate not valid: error: certificate signature failure";
  EXPECT_TRUE(service_log.find(refused) != std::string::npos ||
              intruder_log.find(refused) != std::string::npos)
      << "no failed handshake logged; service: " << service_log << "\nintruder: " << intruder_log;
}

// The secured service logged each participant it let nothing through from (no identity, or one
// of another CA), and only those: `expected` lines.
std::size_t unverified_logged(const std::string& service_log) {
  std::size_t count = 0;
  for (std::size_t at = service_log.find("announced itself"); at != std::string::npos;
       at = service_log.find("announced itself", at + 1))
    ++count;
  return count;
}

// A robot-side service that takes JointCommand: nobody and a self-made identity reach it not at
// all, a trusted operator may not write commands, mato-mpc may. `received` reads the service's
// own count of commands from its status.
template <typename Status>
void check_joint_command_path(const std::string& service, const std::filesystem::path& log,
                              Watch<Status>& watch,
                              const std::function<std::uint64_t(const Status&)>& received) {
  auto first = watch.latest(30 * kSecond);
  ASSERT_TRUE(first) << service << " published no status to a trusted operator";

  // Each intruder keeps trying for 7 s: past the 5 s after which the service logs it.
  for (const As& who : {nobody(), rogue("mato-mpc")}) {
    ClientReport r = run_client(who, {"--seconds", "7", "joint-command"}, kClientTimeout);
    EXPECT_FALSE(r.refused()) << r.text();
    EXPECT_EQ(r.matched(), 0) << "an unauthenticated JointCommand writer matched " << service
                              << ": " << r.text();
    if (who.kind == As::Rogue) expect_handshake_refused(read_text(log), r.log);
  }
  // Both intruders, and not the trusted operator watching all along.
  EXPECT_EQ(unverified_logged(read_text(log)), 2u) << read_text(log);
  auto after = watch.latest(2 * kSecond);
  ASSERT_TRUE(after);
  EXPECT_EQ(received(*after), 0u) << service
                                  << " took commands from an unauthenticated participant";

  ClientReport operator_report =
      run_client(trusted("operator"), {"--seconds", "1", "joint-command"}, kClientTimeout);
  EXPECT_NE(operator_report.refusal().find("Not Allowed By Security"), std::string::npos)
      << operator_report.text();

  ClientReport mpc =
      run_client(trusted("mato-mpc"), {"--seconds", "2", "joint-command"}, kClientTimeout);
  EXPECT_EQ(mpc.matched(), 1) << mpc.text();
  auto got = watch.wait([&](const Status& s) { return received(s) > 0; }, 5 * kSecond);
  ASSERT_TRUE(got);
  EXPECT_GT(received(*got), 0u) << service << " took no command from mato-mpc";
}

TEST(SecuritySystem, GatewayTakesJointCommandsOnlyFromMpc) {
  const auto log = work_dir() / "gateway.log";
  auto gateway =
      start_as(trusted("mato-gateway"), log, MATO_GATEWAY_EXECUTABLE,
               {"--spine", "emulated", "--fifo-priority", "0", "--duration", "120"}, Output::Log);
  Participant participant(domain_as(trusted("operator")));
  Watch<mato_msg_GatewayStatus> watch(participant, topics::gateway_status);
  check_joint_command_path<mato_msg_GatewayStatus>(
      "mato-gateway", log, watch,
      [](const mato_msg_GatewayStatus& s) { return s.commands_accepted + s.commands_rejected; });
}

TEST(SecuritySystem, SimTakesJointCommandsOnlyFromMpc) {
  const auto log = work_dir() / "sim.log";
  auto sim = start_as(trusted("mato-sim"), log, MATO_SIM_EXECUTABLE,
                      {"--motion", kDeploy + "/motions/twisting_jump.yaml", "--clock", "realtime",
                       "--duration", "0"},
                      Output::Log);
  Participant participant(domain_as(trusted("operator")));
  Watch<mato_msg_SimStatus> watch(participant, topics::sim_status);
  check_joint_command_path<mato_msg_SimStatus>(
      "mato-sim", log, watch, [](const mato_msg_SimStatus& s) { return s.commands_received; });
}

// mato-cen: plan requests and cancels only from operators, workers only from mato-wbd.
TEST(SecuritySystem, PlannerTakesPlansFromOperatorsAndWorkersFromWbd) {
  const auto log = work_dir() / "cen.log";
  auto cen = start_as(
      trusted("mato-cen"), log, MATO_CEN_EXECUTABLE,
      {"--robots", kDeploy + "/robots", "--motions", kDeploy + "/motions", "--log-level", "info"},
      Output::Log);
  Participant participant(domain_as(trusted("operator")));
  Watch<mato_msg_PlanStatus> plans(participant, topics::plan_status);
  const std::string motion = kDeploy + "/motions/twisting_jump.yaml";
  auto request = [&](const As& who, std::uint64_t id) {
    return run_client(who,
                      {"--seconds", "7", "plan-request", "--id", std::to_string(id), "--motion",
                       motion, "--robots", kDeploy + "/robots"},
                      kClientTimeout);
  };
  auto status_of = [&](std::uint64_t id, Nanoseconds timeout) {
    return plans.wait([id](const mato_msg_PlanStatus& s) { return s.plan_id == id; }, timeout);
  };

  // Submit: nobody and a self-made operator reach no planner; a trusted operator does.
  for (auto [who, id] : {std::pair{nobody(), 501u}, std::pair{rogue("operator"), 502u}}) {
    ClientReport r = request(who, id);  // 7 s: logged by mato-cen after 5
    EXPECT_EQ(r.matched(), 0) << "plan " << id << ": " << r.text();
    if (who.kind == As::Rogue) expect_handshake_refused(read_text(log), r.log);
  }
  EXPECT_EQ(unverified_logged(read_text(log)), 2u) << read_text(log);
  ClientReport submitted = request(trusted("operator"), 503);
  ASSERT_EQ(submitted.matched(), 1) << submitted.text();
  auto status = status_of(503, 20 * kSecond);
  ASSERT_TRUE(status && status->plan_id == 503u) << "no PlanStatus for the operator's plan";
  for (std::uint64_t id : {501u, 502u}) {
    auto other = status_of(id, kSecond);
    EXPECT_FALSE(other && other->plan_id == id) << "mato-cen answered unauthenticated plan " << id;
  }

  // Pose as a worker or answer for one: nobody and a self-made mato-wbd reach no planner, a
  // trusted operator may not write either topic.
  for (const As& who : {nobody(), rogue("mato-wbd")}) {
    ClientReport ghost =
        run_client(who, {"--seconds", "3", "worker-status", "--worker", "ghost"}, kClientTimeout);
    EXPECT_EQ(ghost.matched(), 0) << ghost.text();
    ClientReport answer =
        run_client(who, {"--seconds", "2", "wholebody-answer", "--id", "503"}, kClientTimeout);
    EXPECT_EQ(answer.matched(), 0) << answer.text();
  }
  for (const char* mode : {"worker-status", "wholebody-answer"}) {
    std::vector<std::string> args{"--seconds", "1", mode};
    if (std::string(mode) == "worker-status") args.insert(args.end(), {"--worker", "ghost"});
    else args.insert(args.end(), {"--id", "503"});
    ClientReport r = run_client(trusted("operator"), args, kClientTimeout);
    EXPECT_NE(r.refusal().find("Not Allowed By Security"), std::string::npos)
        << mode << ": " << r.text();
  }
  status = plans.latest(kSecond);
  ASSERT_TRUE(status);
  EXPECT_NE(std::string(text_of(status->worker)), "ghost");

  // Cancel: nobody's cancel does nothing.
  ClientReport cancel =
      run_client(nobody(), {"--seconds", "2", "plan-cancel", "--id", "503"}, kClientTimeout);
  EXPECT_EQ(cancel.matched(), 0) << cancel.text();
  status = status_of(503, kSecond);
  ASSERT_TRUE(status);
  EXPECT_NE(status->state, mato_msg_PLAN_CANCELLED)
      << "cancelled by an unauthenticated participant";

  // A worker with mato-wbd's identity is one mato-cen hands the plan to.
  auto worker =
      start_as(trusted("mato-wbd"), work_dir() / "worker.log", MATO_SECURITY_CLIENT_EXECUTABLE,
               {"--seconds", "20", "worker-status", "--worker", "trusted-worker"});
  auto assigned = plans.wait(
      [](const mato_msg_PlanStatus& s) {
        return s.plan_id == 503 && std::string(text_of(s.worker)) == "trusted-worker";
      },
      20 * kSecond);
  ASSERT_TRUE(assigned);
  EXPECT_EQ(std::string(text_of(assigned->worker)), "trusted-worker")
      << "the trusted worker got no plan";

  // The trusted operator's cancel does.
  ClientReport cancelled = run_client(
      trusted("operator"), {"--seconds", "2", "plan-cancel", "--id", "503"}, kClientTimeout);
  EXPECT_EQ(cancelled.matched(), 1) << cancelled.text();
  auto end = plans.wait(
      [](const mato_msg_PlanStatus& s) {
        return s.plan_id == 503 && s.state == mato_msg_PLAN_CANCELLED;
      },
      30 * kSecond);
  ASSERT_TRUE(end);
  EXPECT_EQ(end->state, mato_msg_PLAN_CANCELLED);
}

}  // namespace
}  // namespace mato::test::security
