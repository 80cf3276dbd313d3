#include <gtest/gtest.h>

#include "mato/motion/contact_schedule.hpp"
#include "test_support.hpp"

namespace mato::motion {
namespace {

using test::message_of;

constexpr ContactSet kAll = {true, true, true, true};
constexpr ContactSet kNone = {false, false, false, false};

std::array<std::vector<Interval>, kNumLegs> same_for_all_legs(std::vector<Interval> intervals) {
  return {intervals, intervals, intervals, intervals};
}

// The twisting jump of the paper: takeoff 0-0.3 s, aerial 0.3-0.7 s, landing 0.7-1.0 s.
ContactSchedule twisting_jump() {
  return ContactSchedule(same_for_all_legs({{0.0, 0.3}, {0.7, 1.0}}), 1.0, 0.01);
}

// A walking trot: FR+HL and FL+HR alternate (see deploy/motions/trot.yaml).
ContactSchedule trot() {
  const std::vector<Interval> a = {{0.0, 0.3}, {0.5, 0.7}, {0.9, 1.2}};
  const std::vector<Interval> b = {{0.0, 0.1}, {0.3, 0.5}, {0.7, 0.9}, {1.1, 1.2}};
  return ContactSchedule({a, b, b, a}, 1.2, 0.01);
}

TEST(ContactSchedule, TwistingJumpPhases) {
  const std::vector<Phase> expected = {{0.0, 0.3, kAll}, {0.3, 0.7, kNone}, {0.7, 1.0, kAll}};
  EXPECT_EQ(twisting_jump().phases(), expected);
}

TEST(ContactSchedule, StanceIsHalfOpenExceptAtTheHorizonsEnd) {
  const ContactSchedule s = twisting_jump();
  EXPECT_TRUE(s.in_contact(0, 0.0));
  EXPECT_TRUE(s.in_contact(0, 0.2999));
  EXPECT_FALSE(s.in_contact(0, 0.3));  // lifted off at the interval's end
  EXPECT_FALSE(s.in_contact(0, 30 * 0.01));
  EXPECT_FALSE(s.in_contact(0, 0.6999));
  EXPECT_TRUE(s.in_contact(0, 0.7));  // touchdown instant is in stance
  EXPECT_TRUE(s.in_contact(0, 1.0));  // last instant of the horizon
  EXPECT_FALSE(s.in_contact(0, 1.01));
  EXPECT_FALSE(s.in_contact(0, -0.01));
  EXPECT_TRUE(s.is_flight(0.5));
  EXPECT_FALSE(s.is_flight(0.1));
}

TEST(ContactSchedule, KnotQueries) {
  const ContactSchedule s = twisting_jump();
  EXPECT_EQ(s.contacts_at_knot(0, 0.01), kAll);
  EXPECT_EQ(s.contacts_at_knot(29, 0.01), kAll);
  EXPECT_EQ(s.contacts_at_knot(30, 0.01), kNone);
  EXPECT_EQ(s.contacts_at_knot(69, 0.01), kNone);
  EXPECT_EQ(s.contacts_at_knot(70, 0.01), kAll);
  EXPECT_EQ(s.contacts_at_knot(100, 0.01), kAll);
  EXPECT_EQ(s.contacts_at_knot(101, 0.01), kNone);
}

TEST(ContactSchedule, KnotAndTimeQueriesAgreeOnTheGrid) {
  const ContactSchedule s = trot();
  for (int k = 0; k <= 120; ++k)
    EXPECT_EQ(s.contacts_at_knot(k, 0.01), s.contacts(k * 0.01)) << "knot " << k;
}

TEST(ContactSchedule, TouchdownsAndLiftoffs) {
  const ContactSchedule jump = twisting_jump();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_EQ(jump.touchdowns(leg), std::vector<double>{0.7});
    EXPECT_EQ(jump.liftoffs(leg), std::vector<double>{0.3});
    EXPECT_EQ(jump.touchdown_knots(leg, 0.01), std::vector<int>{70});
  }
  const ContactSchedule t = trot();
  EXPECT_EQ(t.touchdowns(index(Leg::FR)), (std::vector<double>{0.5, 0.9}));
  EXPECT_EQ(t.touchdowns(index(Leg::FL)), (std::vector<double>{0.3, 0.7, 1.1}));
  EXPECT_EQ(t.liftoffs(index(Leg::HL)), (std::vector<double>{0.3, 0.7}));
  EXPECT_EQ(t.liftoffs(index(Leg::HR)), (std::vector<double>{0.1, 0.5, 0.9}));
  EXPECT_EQ(t.touchdown_knots(index(Leg::HR), 0.01), (std::vector<int>{30, 70, 110}));
}

TEST(ContactSchedule, TrotPhasesByHand) {
  const ContactSet diagonal_a = {true, false, false, true};  // FR + HL
  const ContactSet diagonal_b = {false, true, true, false};  // FL + HR
  const std::vector<Phase> expected = {{0.0, 0.1, kAll},       {0.1, 0.3, diagonal_a},
                                       {0.3, 0.5, diagonal_b}, {0.5, 0.7, diagonal_a},
                                       {0.7, 0.9, diagonal_b}, {0.9, 1.1, diagonal_a},
                                       {1.1, 1.2, kAll}};
  EXPECT_EQ(trot().phases(), expected);
}

TEST(ContactSchedule, NoContactsIsOneFlightPhase) {
  const ContactSchedule s(std::array<std::vector<Interval>, kNumLegs>{}, 2.0, 0.01);
  EXPECT_EQ(s.phases(), (std::vector<Phase>{{0.0, 2.0, kNone}}));
  EXPECT_TRUE(s.touchdowns(0).empty());
  EXPECT_EQ(s.contacts_at_knot(200, 0.01), kNone);
}

TEST(ContactSchedule, ContactSetNames) {
  EXPECT_EQ(to_string(kAll), "FR+FL+HR+HL");
  EXPECT_EQ(to_string(kNone), "flight");
  EXPECT_EQ(to_string(ContactSet{false, true, true, false}), "FL+HR");
  EXPECT_EQ(leg_index("HR"), 2);
  EXPECT_FALSE(leg_index("RR").has_value());
}

TEST(ContactSchedule, IssuesNameTheLegAndInterval) {
  const auto issue = [](std::vector<Interval> hl) {
    std::array<std::vector<Interval>, kNumLegs> stance{};
    stance[3] = std::move(hl);
    return find_schedule_issue(stance, 1.0, 0.01);
  };
  EXPECT_FALSE(issue({{0.0, 0.3}, {0.7, 1.0}}).has_value());
  const auto check = [&](std::vector<Interval> hl, int interval, const std::string& phrase) {
    const auto found = issue(std::move(hl));
    ASSERT_TRUE(found.has_value()) << phrase;
    EXPECT_EQ(found->leg, 3);
    EXPECT_EQ(found->interval, interval);
    EXPECT_NE(found->message.find(phrase), std::string::npos) << found->message;
  };
  check({{-0.1, 0.3}}, 0, "negative");
  check({{0.0, 0.3}, {0.7, 1.2}}, 1, "beyond the duration");
  check({{0.3, 0.3}}, 0, "<= start");
  check({{0.5, 0.2}}, 0, "<= start");
  check({{0.0, 0.5}, {0.4, 0.8}}, 1, "must not overlap");
  check({{0.0, 0.5}, {0.5, 0.8}}, 1, "merge them");
  check({{0.5, 0.8}, {0.0, 0.2}}, 1, "time order");
  check({{0.0, 0.305}}, 0, "knot grid");
}

TEST(ContactSchedule, ConstructorRejectsBadSchedules) {
  std::array<std::vector<Interval>, kNumLegs> stance{};
  stance[1] = {{0.0, 0.5}, {0.4, 0.8}};
  const std::string msg = message_of([&] { ContactSchedule(stance, 1.0, 0.01); });
  EXPECT_NE(msg.find("FL[1]"), std::string::npos) << msg;
  EXPECT_NE(message_of([] { ContactSchedule({}, 0.0); }).find("duration"), std::string::npos);
}

}  // namespace
}  // namespace mato::motion
