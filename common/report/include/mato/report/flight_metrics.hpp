#pragma once
// How a plan went in the simulator: the executed motion against the plan, on the plan's clock,
// and the whole-log verdict. The numbers the demo's RESULT line, the flight tests and the
// reports' Fig. 8 analog are made of.
#include <string>
#include <vector>

#include "mato/core/types.hpp"
#include "mato/model/model.hpp"
#include "mato/motion/trajectory.hpp"
#include "mato/report/flight_log.hpp"

namespace mato::report {

// Executed and planned quantities at every log sample from the plan's start on (plan time =
// sim time - plan_start; after the plan's end the reference holds its last knot).
struct TrackingSeries {
  std::vector<double> plan_time;     // s
  std::vector<double> yaw, yaw_ref;  // rad, unwrapped (a twist reads pi, not 0)
  std::vector<Vec3> angular_momentum, angular_momentum_ref;  // about the CoM, world axes, kg m^2/s
  std::vector<Vec3> com, com_ref;                            // m, world
};

// Base yaw of q (R = Rz(yaw) Ry(pitch) Rx(roll)), in (-pi, pi].
double yaw_of(const Quat& orientation);
// Roll and pitch of the same decomposition.
Vec3 rpy_of(const Quat& orientation);

// Angular momentum of the logged states from the model (h = A(q) v), the reference from the
// plan's knots (interpolated). Throws mato::Error when the log has no sample at or after
// plan_start.
TrackingSeries tracking_series(const FlightLog& log, const motion::Trajectory& plan,
                               const model::Model& model, double plan_start);

// A flight is judged over the whole log, from the plan's start to the log's end: what the
// robot does after the plan (standing, or tipping over 1 s later) is part of the result.
//   upright     body up-axis z >= min_up at every sample (not for zero-gravity plans)
//   no fall     no link other than a foot touches the terrain
//   height      base z >= min_height_fraction x the plan's final base z at every sample from
//               the plan's end on (every plan ends in stance: its end is after its last landing)
//               (not for zero-gravity plans)
//   at rest     mean |v_base| < max_end_speed and mean |omega_base| < max_end_omega over the
//               last rest_window of the log
//   final yaw   |yaw at the log's end - the plan's final yaw| <= max_yaw_error_deg; for
//               zero-gravity plans every sample after the plan's end must be within
//               max_zero_g_yaw_error_deg of the plan's final yaw (flown against planned: the
//               plan's own final yaw, whatever it is)
//   final xy    |base xy at the log's end - the plan's final base xy| <= max_xy_error
//   long enough the log lasts at least min_time_after_end past the plan's end
// A plan without a single stance knot is a zero-gravity plan (nothing to stand on).
struct FlightCriteria {
  double min_up = 0.8;               // z of the base's up axis in the world
  double min_height_fraction = 0.5;  // of the plan's final base height
  double rest_window = 0.2;          // s at the log's end
  double max_end_speed = 0.15;       // m/s
  double max_end_omega = 0.3;        // rad/s
  double max_yaw_error_deg = 15.0;
  double max_zero_g_yaw_error_deg = 5.0;
  double max_xy_error = 0.25;       // m
  double min_time_after_end = 2.0;  // s
};

struct FlightMetrics {
  bool zero_gravity = false;            // the plan never touches the ground
  double plan_duration = 0.0;           // s
  double time_after_end = 0.0;          // s flown (logged) after the plan's end
  double yaw_change_deg = 0.0;          // executed: yaw at the log's end - yaw at the plan's start
  double planned_yaw_change_deg = 0.0;  // the plan's last knot - its first
  double yaw_error_deg = 0.0;           // yaw at the log's end - the plan's final yaw (signed)
  double max_yaw_error_after_end_deg = 0.0;  // worst |yaw - plan's final yaw| after the plan's end
  double xy_error = 0.0;                     // m, |base xy at the log's end - plan's final base xy|
  double min_up = 1.0;                // worst up-axis z from the plan's start to the log's end
  double min_up_time = 0.0;           // plan time of that sample, s
  double min_height_after_end = 0.0;  // m, lowest base z after the plan's end
  double planned_final_height = 0.0;  // base z of the plan's last knot, m
  double final_height = 0.0;          // base z at the log's end, m
  double final_roll_deg = 0.0, final_pitch_deg = 0.0;  // at the log's end
  double end_speed = 0.0;     // m/s, mean |v_base| over the last rest_window
  double end_omega = 0.0;     // rad/s, mean |omega_base| over the last rest_window
  bool body_contact = false;  // a non-foot link touched the terrain after the plan's start
  bool upright = false;       // up-axis z >= min_up at every sample (zero gravity: true)
  bool verdict = false;       // every criterion of FlightCriteria holds
  std::string failure;        // the criteria that failed, "; "-separated ("" when verdict)
  // Worst tracking errors over the plan's duration.
  double max_yaw_error_deg = 0.0;
  double max_com_error = 0.0;               // m
  double max_angular_momentum_error = 0.0;  // kg m^2/s
};

// `series` is tracking_series of `log` (it starts at the plan's start, so the plan's start is
// already in it).
FlightMetrics flight_metrics(const TrackingSeries& series, const FlightLog& log,
                             const motion::Trajectory& plan, const FlightCriteria& criteria = {});

// z of the base's up axis in the world (1 upright, 0 on its side, -1 on its back).
double up_axis_z(const Quat& orientation);

}  // namespace mato::report
