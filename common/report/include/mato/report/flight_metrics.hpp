#pragma once
// How a plan went in the simulator: the executed motion against the plan, on the plan's clock.
// The numbers the demo's RESULT line and the reports' Fig. 8 analog are made of.
#include <vector>

#include "mato/core/types.hpp"
#include "mato/model/model.hpp"
#include "mato/motion/trajectory.hpp"
#include "mato/report/flight_log.hpp"

namespace mato::report {

// Executed and planned quantities at every log sample from the plan's start on (plan time =
// sim time - plan_start; after the plan's end the reference holds its last knot).
struct TrackingSeries {
  std::vector<double> plan_time;                          // s
  std::vector<double> yaw, yaw_ref;                       // rad, unwrapped (a twist reads pi, not 0)
  std::vector<Vec3> angular_momentum, angular_momentum_ref;  // about the CoM, world axes, kg m^2/s
  std::vector<Vec3> com, com_ref;                         // m, world
};

// Base yaw of q (R = Rz(yaw) Ry(pitch) Rx(roll)), in (-pi, pi].
double yaw_of(const Quat& orientation);
// Roll and pitch of the same decomposition.
Vec3 rpy_of(const Quat& orientation);

// Angular momentum of the logged states from the model (h = A(q) v), the reference from the
// plan's knots (interpolated). Throws mato::Error when the log has no sample at or after
// plan_start.
TrackingSeries tracking_series(const FlightLog& log, const motion::Trajectory& plan, const model::Model& model,
                               double plan_start);

// The landing is judged `settle_time` after the plan's end (or at the log's end, if sooner):
// what the plan achieved, not what the controller does afterwards (standing up, walking off).
struct UprightCriteria {
  double settle_time = 0.5;       // s after the plan's last knot
  double max_tilt_deg = 30.0;     // |roll| and |pitch| then
  double max_sag = 0.10;          // m: base height may be this much below the plan's final one
};

struct FlightMetrics {
  double judged_at = 0.0;               // plan time at which the landing is judged (s)
  double yaw_change_deg = 0.0;          // executed: yaw then - yaw at the plan's start
  double planned_yaw_change_deg = 0.0;  // the plan's last knot - its first
  double final_roll_deg = 0.0, final_pitch_deg = 0.0;  // then
  double final_height = 0.0;            // base z then, m
  double planned_final_height = 0.0;    // base z of the plan's last knot, m
  bool body_contact = false;            // a non-foot link touched the terrain between the start and then
  bool upright = false;                 // tilt and sag within UprightCriteria and no body contact
  // Worst tracking errors over the plan's duration.
  double max_yaw_error_deg = 0.0;
  double max_com_error = 0.0;               // m
  double max_angular_momentum_error = 0.0;  // kg m^2/s
};

FlightMetrics flight_metrics(const TrackingSeries& series, const FlightLog& log, const motion::Trajectory& plan,
                             double plan_start, const UprightCriteria& criteria = {});

}  // namespace mato::report
