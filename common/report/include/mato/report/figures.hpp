#pragma once
// The paper's figures as mato::report::Figure data, from plan records and tracking series.
// Each takes what it compares as (label, data) pairs so a report can show whatever it has.
#include <string>
#include <utility>
#include <vector>

#include "mato/report/figure.hpp"
#include "mato/report/flight_metrics.hpp"
#include "mato/report/plan_record.hpp"

namespace mato::report {

template <typename T> using Labelled = std::vector<std::pair<std::string, T>>;

// Fig. 4 analog: foot height (z of the trajectory's foot-frame origins, the foot-sphere centres)
// against time for the given legs, one series per (plan, leg), and the ground as a line.
Figure foot_height_figure(const std::string& name, const Labelled<motion::Trajectory>& plans,
                          const std::vector<int>& legs, double ground_height);

// Fig. 5 analog: base yaw (deg, unwrapped) against time, one series per trajectory.
Figure yaw_figure(const std::string& name, const std::string& title,
                  const Labelled<motion::Trajectory>& plans);

// Fig. 6 analog, left: the equimomental ellipsoid's semi-axes per CEN knot (time = knot * dt).
Figure semi_axes_figure(const std::string& name, const Labelled<const PlanRecord*>& records);
// Fig. 6 analog, right: centroidal angular momentum about z against time.
Figure angular_momentum_z_figure(const std::string& name, const std::string& title,
                                 const Labelled<motion::Trajectory>& plans);

// Fig. 8 analog: executed against planned yaw (deg) / angular momentum z, per controller; the
// reference is drawn once (from the first series).
Figure tracking_yaw_figure(const std::string& name, const Labelled<TrackingSeries>& flights);
Figure tracking_momentum_figure(const std::string& name, const Labelled<TrackingSeries>& flights);

}  // namespace mato::report
