// The consensus references <-> their samples: each quantity lands where the IDL comments say
// (written out by hand here), exact round trips of random references with the shipped twisting
// jump as the motion, and malformed samples or answers rejected naming the field.
#include <cmath>
#include <limits>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mato/core/clock.hpp"
#include "mato/dds/convert_consensus.hpp"
#include "mato/dds/validate.hpp"
#include "mato/motion/motion_spec_yaml.hpp"

namespace mato::dds {
namespace {

using ::testing::HasSubstr;

const std::string kDeploy = MATO_DEPLOY_DIR;

motion::MotionSpec twisting_jump() {
  return motion::load_motion_spec(kDeploy + "/motions/twisting_jump.yaml", kDeploy + "/robots");
}

struct Random {
  std::mt19937 rng;
  std::uniform_real_distribution<double> u{-2.0, 2.0};
  explicit Random(unsigned seed) : rng(seed) {}
  double operator()() { return u(rng); }
  Vec3 vec3() { return Vec3((*this)(), (*this)(), (*this)()); }
  motion::LegVectors legs() {
    motion::LegVectors m;
    for (int i = 0; i < m.size(); ++i) m.data()[i] = (*this)();
    return m;
  }
  Mat3 symmetric() {
    Mat3 a;
    for (int i = 0; i < 9; ++i) a.data()[i] = (*this)();
    return a * a.transpose();  // symmetric, non-negative diagonal
  }
  Quat unit_quaternion() { return Quat((*this)(), (*this)(), (*this)(), (*this)()).normalized(); }
};

CentroidalWork random_work(const motion::MotionSpec& spec, bool with_inertia, unsigned seed) {
  Random r(seed);
  CentroidalWork work;
  work.plan_id = 41;
  work.iteration = 2;
  work.continued = with_inertia;  // both values travel
  work.worker = "wbd-a";
  work.planner = "cen-b";
  work.attempt = 3;
  work.stats = {true, 37, 1.25, 12.5, 3e-9, "Solve_Succeeded"};
  work.spec = spec;
  for (int k = 0; k < spec.knot_count(); ++k) {
    wholebody::CentroidalKnot knot;
    knot.time = spec.knot_time(k);
    knot.com = r.vec3();
    knot.momentum << r.vec3(), r.vec3();
    knot.orientation = r.unit_quaternion();
    knot.feet = r.legs();
    knot.forces = r.legs();
    knot.contacts = spec.contacts_at_knot(k);
    if (with_inertia) knot.inertia = r.symmetric();
    work.reference.knots.push_back(knot);
  }
  return work;
}

WholeBodyAnswer random_answer(std::size_t knots, bool usable, unsigned seed) {
  Random r(seed);
  WholeBodyAnswer answer;
  answer.plan_id = 41;
  answer.iteration = 2;
  answer.worker = "wbd-a";
  answer.attempt = 3;
  answer.stats = {false, 200, 4.5, 0.75, 2e-7, "iteration budget used up"};
  answer.usable = usable;
  answer.reason = usable ? "" : "the whole-body solve ended NumericalFailure";
  for (std::size_t k = 0; k < knots; ++k) {
    motion::TrajectoryKnot knot;
    knot.time = 0.01 * static_cast<double>(k);
    for (int i = 0; i < motion::kConfigSize; ++i) knot.q[i] = r();
    knot.q.segment<4>(3) = r.unit_quaternion().coeffs();
    for (int i = 0; i < motion::kVelocitySize; ++i) knot.v[i] = r();
    for (int i = 0; i < kNumJoints; ++i) knot.tau[i] = r();
    knot.h << r.vec3(), r.vec3();
    knot.com = r.vec3();
    knot.feet = r.legs();
    knot.forces = r.legs();
    for (auto& c : knot.contacts) c = r() > 0.0;
    answer.trajectory.knots.push_back(knot);
    if (!usable) continue;
    centroidal::ReferenceKnot f;
    f.com = knot.com;
    f.linear_momentum = knot.h.head<3>();
    f.angular_momentum = knot.h.tail<3>();
    f.feet = r.legs();
    f.inertia = r.symmetric();
    answer.feedback.knots.push_back(f);
  }
  return answer;
}

TEST(ConvertConsensus, CentroidalReferenceFollowsTheLayout) {
  const CentroidalWork work = random_work(twisting_jump(), true, 1);
  const auto msg = to_msg(work);
  ASSERT_EQ(msg->knots._length, work.reference.knots.size());
  EXPECT_EQ(msg->plan_id, 41u);
  EXPECT_EQ(msg->iteration, 2u);
  EXPECT_TRUE(msg->continued);
  EXPECT_STREQ(msg->worker, "wbd-a");
  EXPECT_EQ(msg->request.plan_id, 41u);
  EXPECT_STREQ(msg->request.motion, "twisting_jump");
  EXPECT_EQ(msg->request.duration_ns, to_nanoseconds(work.spec.duration));
  EXPECT_EQ(msg->stats.solver_iterations, 37u);
  EXPECT_STREQ(msg->stats.message, "Solve_Succeeded");
  const wholebody::CentroidalKnot& in = work.reference.knots[7];
  const mato_msg_CentroidalKnot& out = msg->knots._buffer[7];
  EXPECT_EQ(out.time_ns, 70'000'000);
  EXPECT_EQ(out.linear_momentum[2], in.momentum[2]);
  EXPECT_EQ(out.angular_momentum[0], in.momentum[3]);  // h = [k; l]
  EXPECT_EQ(out.orientation[0], in.orientation.x());   // x y z w
  EXPECT_EQ(out.orientation[3], in.orientation.w());
  EXPECT_EQ(out.foot_position[2][1], in.feet(1, 2));  // leg HR, y
  EXPECT_EQ(out.contact_force[3][0], in.forces(0, 3));
  EXPECT_TRUE(out.has_ellipsoid_inertia);
  EXPECT_EQ(out.ellipsoid_inertia[1], (*in.inertia)(0, 1));  // row-major
  EXPECT_EQ(out.ellipsoid_inertia[5], (*in.inertia)(1, 2));
  EXPECT_EQ(validate(msg.get()), std::nullopt);
}

TEST(ConvertConsensus, CentroidalReferenceRoundTripsExactly) {
  for (bool with_inertia : {true, false}) {
    const CentroidalWork work = random_work(twisting_jump(), with_inertia, 2);
    const CentroidalWork back = from_msg(to_msg(work).get());
    EXPECT_EQ(back.plan_id, work.plan_id);
    EXPECT_EQ(back.iteration, work.iteration);
    EXPECT_EQ(back.continued, work.continued);
    EXPECT_EQ(back.worker, work.worker);
    EXPECT_EQ(back.planner, work.planner);
    EXPECT_EQ(back.attempt, work.attempt);
    EXPECT_EQ(back.stats, work.stats);
    EXPECT_TRUE(back.spec == work.spec);
    ASSERT_EQ(back.reference.knots.size(), work.reference.knots.size());
    for (std::size_t k = 0; k < work.reference.knots.size(); ++k) {
      const wholebody::CentroidalKnot& a = work.reference.knots[k];
      const wholebody::CentroidalKnot& b = back.reference.knots[k];
      EXPECT_NEAR(b.time, a.time, 0.5e-9);
      EXPECT_EQ(b.com, a.com);
      EXPECT_EQ(b.momentum, a.momentum);
      EXPECT_EQ(b.orientation.coeffs(), a.orientation.coeffs());
      EXPECT_EQ(b.feet, a.feet);
      EXPECT_EQ(b.forces, a.forces);
      EXPECT_EQ(b.contacts, a.contacts);
      ASSERT_EQ(b.inertia.has_value(), with_inertia);
      if (with_inertia) {
        EXPECT_EQ(*b.inertia, *a.inertia);
      }
    }
  }
}

TEST(ConvertConsensus, WholeBodyReferenceFollowsTheLayout) {
  const WholeBodyAnswer answer = random_answer(12, true, 3);
  const auto msg = to_msg(answer);
  ASSERT_EQ(msg->knots._length, 12u);
  EXPECT_TRUE(msg->usable);
  const motion::TrajectoryKnot& in = answer.trajectory.knots[5];
  const centroidal::ReferenceKnot& f = answer.feedback.knots[5];
  const mato_msg_WholeBodyKnot& out = msg->knots._buffer[5];
  EXPECT_EQ(out.time_ns, 50'000'000);
  EXPECT_EQ(out.base.orientation[3], in.q[6]);       // q = [p, x y z w, joints]
  EXPECT_EQ(out.base.angular_velocity[1], in.v[4]);  // v = [linear, angular, joints]
  EXPECT_EQ(out.joints.position[11], in.q[18]);
  EXPECT_EQ(out.joints.effort[4], in.tau[4]);
  EXPECT_EQ(out.angular_momentum[2], in.h[5]);
  EXPECT_EQ(out.foot_position[1][2], in.feet(2, 1));  // foot-sphere centre
  EXPECT_EQ(out.foothold[1][2], f.feet(2, 1));        // contact point
  EXPECT_EQ(out.crb_inertia[3], f.inertia(1, 0));     // row-major
  EXPECT_EQ(validate(msg.get()), std::nullopt);
}

TEST(ConvertConsensus, WholeBodyReferenceRoundTripsExactly) {
  for (bool usable : {true, false}) {
    const WholeBodyAnswer answer = random_answer(30, usable, 4);
    const WholeBodyAnswer back = from_msg(to_msg(answer).get());
    EXPECT_EQ(back.plan_id, answer.plan_id);
    EXPECT_EQ(back.iteration, answer.iteration);
    EXPECT_EQ(back.worker, answer.worker);
    EXPECT_EQ(back.attempt, answer.attempt);
    EXPECT_FALSE(back.declined);
    EXPECT_EQ(back.stats, answer.stats);
    EXPECT_EQ(back.usable, usable);
    EXPECT_EQ(back.reason, answer.reason);
    ASSERT_EQ(back.trajectory.size(), answer.trajectory.size());
    for (std::size_t k = 0; k < answer.trajectory.size(); ++k) {
      motion::TrajectoryKnot a = answer.trajectory.knots[k];
      const motion::TrajectoryKnot& b = back.trajectory.knots[k];
      EXPECT_NEAR(b.time, a.time, 0.5e-9);
      a.time = b.time;
      EXPECT_TRUE(a == b) << "knot " << k;
    }
    ASSERT_EQ(back.feedback.knots.size(), answer.feedback.knots.size());
    for (std::size_t k = 0; k < answer.feedback.knots.size(); ++k) {
      const centroidal::ReferenceKnot& a = answer.feedback.knots[k];
      const centroidal::ReferenceKnot& b = back.feedback.knots[k];
      EXPECT_EQ(b.com, a.com);
      EXPECT_EQ(b.linear_momentum, a.linear_momentum);
      EXPECT_EQ(b.angular_momentum, a.angular_momentum);
      EXPECT_EQ(b.feet, a.feet);
      EXPECT_EQ(b.inertia, a.inertia);
    }
  }
}

TEST(ConvertConsensus, AFailedAnswerMayCarryNoKnots) {
  WholeBodyAnswer answer = random_answer(0, false, 5);
  const WholeBodyAnswer back = from_msg(to_msg(answer).get());
  EXPECT_FALSE(back.usable);
  EXPECT_TRUE(back.trajectory.empty());
  EXPECT_EQ(back.reason, answer.reason);
}

TEST(ConvertConsensus, LongTextIsCutToWhatTheWireHolds) {
  WholeBodyAnswer answer = random_answer(2, false, 6);
  answer.reason = std::string(400, 'r');
  answer.stats.message = std::string(300, 'm');
  const WholeBodyAnswer back = from_msg(to_msg(answer).get());
  EXPECT_EQ(back.reason, std::string(255, 'r'));
  EXPECT_EQ(back.stats.message, std::string(127, 'm'));
}

TEST(ConvertConsensus, InconsistentAnswersAreRefused) {
  WholeBodyAnswer answer = random_answer(4, true, 7);
  answer.feedback.knots[2].com.x() += 1e-12;  // the CoM travels once: it must be the trajectory's
  EXPECT_THAT([&] { (void)to_msg(answer); },
              ::testing::ThrowsMessage<Error>(HasSubstr("feedback knot 2 has a CoM or momentum")));
  answer = random_answer(4, true, 7);
  answer.feedback.knots.pop_back();
  EXPECT_THAT([&] { (void)to_msg(answer); },
              ::testing::ThrowsMessage<Error>(HasSubstr("3 feedback knots for 4")));
  answer = random_answer(4, false, 7);
  answer.feedback.knots.resize(4);
  EXPECT_THROW((void)to_msg(answer), Error);
}

TEST(ConvertConsensus, BadSamplesAreRejectedNamingTheField) {
  const CentroidalWork work = random_work(twisting_jump(), false, 8);
  auto msg = to_msg(work);
  msg->knots._buffer[3].com[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(
      [&] { (void)from_msg(msg.get()); },
      ::testing::ThrowsMessage<Error>(HasSubstr("CentroidalReference.knots[3].com[1] is NaN")));
  msg = to_msg(work);
  msg->knots._buffer[4].orientation[3] *= 1.5;
  EXPECT_THAT([&] { (void)from_msg(msg.get()); },
              ::testing::ThrowsMessage<Error>(
                  HasSubstr("CentroidalReference.knots[4].orientation has norm")));
  msg = to_msg(work);
  msg->request.duration_ns = 0;
  EXPECT_THAT([&] { (void)from_msg(msg.get()); },
              ::testing::ThrowsMessage<Error>(
                  HasSubstr("CentroidalReference.request: PlanRequest.duration_ns")));
  msg = to_msg(work);
  msg->request.plan_id = 5;
  EXPECT_THAT(
      [&] { (void)from_msg(msg.get()); },
      ::testing::ThrowsMessage<Error>(HasSubstr("request.plan_id = 5 is not the plan_id 41")));

  auto answer = to_msg(random_answer(6, true, 9));
  answer->knots._buffer[2].foothold[0][2] = std::numeric_limits<double>::infinity();
  EXPECT_THAT([&] { (void)from_msg(answer.get()); },
              ::testing::ThrowsMessage<Error>(
                  HasSubstr("WholeBodyReference.knots[2].foothold[0][2] is +Inf")));
  answer = to_msg(random_answer(0, false, 9));
  answer->usable = true;
  EXPECT_THAT([&] { (void)from_msg(answer.get()); },
              ::testing::ThrowsMessage<Error>(
                  HasSubstr("WholeBodyReference.knots is empty although usable")));
  answer = to_msg(random_answer(6, true, 9));
  answer->declined = true;
  EXPECT_THAT([&] { (void)from_msg(answer.get()); },
              ::testing::ThrowsMessage<Error>(
                  HasSubstr("WholeBodyReference.declined is true although usable")));
}

TEST(ConvertConsensus, ADeclineTravels) {
  WholeBodyAnswer declined = random_answer(0, false, 3);
  declined.declined = true;
  const WholeBodyAnswer back = from_msg(to_msg(declined).get());
  EXPECT_TRUE(back.declined);
  EXPECT_FALSE(back.usable);
  EXPECT_EQ(back.attempt, 3u);
  WholeBodyAnswer impossible = random_answer(4, true, 3);
  impossible.declined = true;
  EXPECT_THAT(
      [&] { (void)to_msg(impossible); },
      ::testing::ThrowsMessage<Error>(HasSubstr("a declined whole-body answer cannot be usable")));
}

TEST(ValidateConsensus, WorkerAndPlannerStatusClaimAndCancel) {
  Sample<mato_msg_WorkerStatus> worker;
  EXPECT_EQ(validate(worker.get()), "WorkerStatus.worker is empty");
  assign(worker->worker, "host/42");
  EXPECT_EQ(validate(worker.get()), "WorkerStatus.heartbeat_period_s = 0 must be positive");
  worker->heartbeat_period_s = 0.5;
  EXPECT_EQ(validate(worker.get()), std::nullopt);
  worker->state = static_cast<mato_msg_WorkerState>(7);
  EXPECT_EQ(validate(worker.get()), "WorkerStatus.state = 7 is not a valid enumerator");

  Sample<mato_msg_PlannerStatus> planner;
  EXPECT_EQ(validate(planner.get()), "PlannerStatus.planner is empty");
  assign(planner->planner, "host/43");
  EXPECT_EQ(validate(planner.get()), "PlannerStatus.heartbeat_period_s = 0 must be positive");
  planner->heartbeat_period_s = 0.5;
  EXPECT_EQ(validate(planner.get()), std::nullopt);
  planner->running = 2;
  EXPECT_EQ(validate(planner.get()),
            "PlannerStatus.running = 2; a planner runs one plan at a time");

  Sample<mato_msg_PlanClaim> claim;
  EXPECT_EQ(validate(claim.get()), "PlanClaim.planner is empty");
  assign(claim->planner, "host/43");
  EXPECT_EQ(validate(claim.get()), std::nullopt);
  claim->state = static_cast<mato_msg_ClaimState>(9);
  EXPECT_EQ(validate(claim.get()), "PlanClaim.state = 9 is not a valid enumerator");

  Sample<mato_msg_PlanCancel> cancel;
  EXPECT_EQ(validate(cancel.get()), std::nullopt);
  std::memset(cancel->reason, 'x', sizeof cancel->reason);
  EXPECT_EQ(validate(cancel.get()), "PlanCancel.reason is not NUL-terminated within 256 bytes");
}

// Values no mato-cen sends, refused before they reach the claim rule (a forged attempt of
// 4e9 would make every planner wait on it, and wrap around when the plan moved).
TEST(ValidateConsensus, FleetSamplesOutsideTheirRanges) {
  Sample<mato_msg_PlannerStatus> planner;
  assign(planner->planner, "cen-a");
  planner->heartbeat_period_s = std::nan("");
  EXPECT_EQ(validate(planner.get()), "PlannerStatus.heartbeat_period_s is NaN");
  planner->heartbeat_period_s = 1e9;
  EXPECT_EQ(validate(planner.get()),
            "PlannerStatus.heartbeat_period_s = 1000000000 is above 100 s");
  planner->heartbeat_period_s = 100.0;
  EXPECT_EQ(validate(planner.get()), std::nullopt);
  planner->queued = kMaxPlannerLoad;
  EXPECT_EQ(validate(planner.get()),
            "PlannerStatus.queued = 10001 is above the 10000 plans a planner may hold");

  Sample<mato_msg_PlanClaim> claim;
  assign(claim->planner, "cen-a");
  claim->attempt = kMaxPlanAttempt;
  claim->load = kMaxPlannerLoad;
  EXPECT_EQ(validate(claim.get()), std::nullopt);
  claim->attempt = 4'000'000'000u;
  EXPECT_EQ(validate(claim.get()),
            "PlanClaim.attempt = 4000000000 is above 1000: no plan moves that often");
  claim->attempt = 0;
  claim->load = kMaxPlannerLoad + 1;
  EXPECT_EQ(validate(claim.get()),
            "PlanClaim.load = 10002 is above the 10001 plans a planner may own");
}

}  // namespace
}  // namespace mato::dds
