#include "mato/motion/contact_schedule.hpp"

#include <algorithm>
#include <cmath>

#include "mato/core/error.hpp"
#include "time_grid.hpp"

namespace mato::motion {

using detail::kTimeTolerance;

std::optional<ScheduleIssue> find_schedule_issue(
    const std::array<std::vector<Interval>, kNumLegs>& stance, double duration, double time_step) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto& intervals = stance[static_cast<std::size_t>(leg)];
    for (std::size_t i = 0; i < intervals.size(); ++i) {
      const Interval& in = intervals[i];
      const auto issue = [&](std::string message) {
        return ScheduleIssue{leg, static_cast<int>(i), std::move(message)};
      };
      if (!std::isfinite(in.start) || !std::isfinite(in.end)) return issue("times must be finite");
      if (in.start < 0.0) return issue(fmt::format("start {} s is negative", in.start));
      if (in.end <= in.start) return issue(fmt::format("end {} s <= start {} s", in.end, in.start));
      if (in.end > duration + kTimeTolerance) {
        return issue(fmt::format("end {} s is beyond the duration {} s", in.end, duration));
      }
      if (time_step > 0.0) {
        for (double t : {in.start, in.end}) {
          if (!detail::on_grid(t, time_step)) {
            return issue(fmt::format("{} s is not on the knot grid (a multiple of time_step {} s)",
                                     t, time_step));
          }
        }
      }
      if (i > 0) {
        const Interval& previous = intervals[i - 1];
        if (in.start < previous.start) {
          return issue(fmt::format(
              "starts at {} s, before the previous interval [{}, {}]: list a leg's stance "
              "intervals in time order",
              in.start, previous.start, previous.end));
        }
        if (std::abs(in.start - previous.end) <= kTimeTolerance) {
          return issue(fmt::format(
              "starts at {} s where the previous interval ends: touching stance intervals "
              "are one interval, merge them",
              in.start));
        }
        if (in.start < previous.end) {
          return issue(fmt::format(
              "starts at {} s, before the previous interval [{}, {}] ends: stance intervals "
              "of a leg must not overlap",
              in.start, previous.start, previous.end));
        }
      }
    }
  }
  return std::nullopt;
}

ContactSchedule::ContactSchedule(std::array<std::vector<Interval>, kNumLegs> stance,
                                 double duration, double time_step)
    : stance_(std::move(stance)), duration_(duration) {
  ensure(std::isfinite(duration) && duration > 0.0,
         "contact schedule: duration must be positive, got {}", duration);
  if (auto issue = find_schedule_issue(stance_, duration_, time_step)) {
    fail("contact schedule: {}[{}]: {}", leg_name(issue->leg), issue->interval, issue->message);
  }
}

bool ContactSchedule::in_contact(int leg, double t) const {
  for (const Interval& in : stance(leg)) {
    const bool after_start = t >= in.start - kTimeTolerance;
    const bool before_end = t < in.end - kTimeTolerance;
    const bool final_instant =
        std::abs(in.end - duration_) <= kTimeTolerance && std::abs(t - duration_) <= kTimeTolerance;
    if (after_start && (before_end || final_instant)) return true;
  }
  return false;
}

ContactSet ContactSchedule::contacts(double t) const {
  ContactSet out{};
  for (int leg = 0; leg < kNumLegs; ++leg) out[static_cast<std::size_t>(leg)] = in_contact(leg, t);
  return out;
}

ContactSet ContactSchedule::contacts_at_knot(int k, double time_step) const {
  ensure(time_step > 0.0, "contacts_at_knot: time_step must be positive, got {}", time_step);
  // Compare knot indices, not times, so that k * dt rounding never moves a switch by one knot.
  const long last = detail::nearest_knot(duration_, time_step);
  ContactSet out{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (const Interval& in : stance(leg)) {
      const long first_knot = detail::nearest_knot(in.start, time_step);
      const long end_knot = detail::nearest_knot(in.end, time_step);
      if (k >= first_knot && (k < end_knot || (end_knot == last && k == last))) {
        out[static_cast<std::size_t>(leg)] = true;
      }
    }
  }
  return out;
}

std::vector<Phase> ContactSchedule::phases() const {
  std::vector<double> cuts = {0.0, duration_};
  for (const auto& intervals : stance_) {
    for (const Interval& in : intervals) {
      cuts.push_back(in.start);
      cuts.push_back(in.end);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end(),
                         [](double a, double b) { return b - a <= kTimeTolerance; }),
             cuts.end());

  std::vector<Phase> out;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const ContactSet set = contacts(0.5 * (cuts[i] + cuts[i + 1]));
    if (!out.empty() && out.back().contacts == set) {
      out.back().end = cuts[i + 1];
    } else {
      out.push_back(Phase{cuts[i], cuts[i + 1], set});
    }
  }
  return out;
}

std::vector<double> ContactSchedule::touchdowns(int leg) const {
  std::vector<double> out;
  for (const Interval& in : stance(leg)) {
    if (in.start > kTimeTolerance) out.push_back(in.start);
  }
  return out;
}

std::vector<double> ContactSchedule::liftoffs(int leg) const {
  std::vector<double> out;
  for (const Interval& in : stance(leg)) {
    if (in.end < duration_ - kTimeTolerance) out.push_back(in.end);
  }
  return out;
}

std::vector<int> ContactSchedule::touchdown_knots(int leg, double time_step) const {
  ensure(time_step > 0.0, "touchdown_knots: time_step must be positive, got {}", time_step);
  std::vector<int> out;
  for (double t : touchdowns(leg))
    out.push_back(static_cast<int>(detail::nearest_knot(t, time_step)));
  return out;
}

}  // namespace mato::motion
