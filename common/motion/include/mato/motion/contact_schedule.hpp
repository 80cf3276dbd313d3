#pragma once
// The contact schedule of a motion: for each leg, the time intervals it spends in stance.
//
// Convention: a stance interval [start, end] is half-open in time, [start, end): the foot touches
// down at `start` and has lifted off at `end`. The single exception is the horizon's last
// instant: an interval ending at the duration also covers t = duration, so the final knot of a
// motion that ends standing is in contact. Flight = no leg in stance.
#include <optional>
#include <string>
#include <vector>

#include "mato/motion/legs.hpp"

namespace mato::motion {

struct Interval {
  double start = 0.0;  // s
  double end = 0.0;    // s
  bool operator==(const Interval&) const = default;
};

// A maximal time span over which the contact set does not change.
struct Phase {
  double start = 0.0;  // s
  double end = 0.0;    // s
  ContactSet contacts{};
  bool operator==(const Phase&) const = default;
};

// What is wrong with a schedule, located precisely enough for the YAML loader to point at it.
struct ScheduleIssue {
  int leg = 0;
  int interval = 0;     // index within the leg's list
  std::string message;  // e.g. "end 0.2 <= start 0.3"
};

// Checks 0 <= start < end <= duration, intervals sorted, not overlapping or touching, and (when
// time_step > 0) every boundary on the knot grid. nullopt when the schedule is valid.
std::optional<ScheduleIssue> find_schedule_issue(
    const std::array<std::vector<Interval>, kNumLegs>& stance, double duration, double time_step);

class ContactSchedule {
 public:
  ContactSchedule() = default;
  // Throws mato::Error naming the leg and interval when find_schedule_issue reports a problem.
  ContactSchedule(std::array<std::vector<Interval>, kNumLegs> stance, double duration,
                  double time_step = 0.0);

  double duration() const { return duration_; }
  const std::vector<Interval>& stance(int leg) const {
    return stance_.at(static_cast<std::size_t>(leg));
  }
  const std::array<std::vector<Interval>, kNumLegs>& stance() const { return stance_; }

  // Contact flags at time t (times outside [0, duration] have no contact).
  bool in_contact(int leg, double t) const;
  ContactSet contacts(double t) const;
  // Contact flags at knot k of a grid t_k = k * time_step (exact on the grid, no rounding drift).
  ContactSet contacts_at_knot(int k, double time_step) const;
  bool is_flight(double t) const { return count(contacts(t)) == 0; }

  // The phases covering [0, duration] in order; consecutive phases differ in their contact set.
  std::vector<Phase> phases() const;
  // Instants a leg's foot lands (interval starts after t = 0) and leaves (ends before the
  // duration).
  std::vector<double> touchdowns(int leg) const;
  std::vector<double> liftoffs(int leg) const;
  // Knot indices of those instants on a grid of the given time step.
  std::vector<int> touchdown_knots(int leg, double time_step) const;

  bool operator==(const ContactSchedule&) const = default;

 private:
  std::array<std::vector<Interval>, kNumLegs> stance_{};
  double duration_ = 0.0;
};

}  // namespace mato::motion
