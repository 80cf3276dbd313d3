#pragma once
// Contract: the bounds a plan must meet (issue 20, "Done when"). Plain data with the issue's
// values as defaults; force-like bounds are fractions of the robot's weight m * 9.81 N
// (standard gravity, so that a zero-g motion is judged on the same scale as the others).
namespace mato::check {

struct CheckBounds {
  double dynamics_fraction = 0.01;  // dynamics / momentum residual rows <= this * weight (N, N m)
  double integration = 0.01;        // |(q' (-) q) / dt - v'| <= this (m/s, rad/s); chosen
  double stance_speed = 0.1;        // m/s, foot-sphere centre of a stance foot
  double stance_distance = 0.005;   // m, |sphere distance to the surface| of a stance foot
  double landing_distance = 0.001;  // m, same at the first knot of a stance after a swing
  double stance_drift = 0.01;       // m, max distance from the stance's first foot position
  // m, sphere distance of a swing foot >= this: zero up to round-off (a foot placed on the
  // ground by the spec's initial pose sits at -2e-11 m).
  double swing_clearance = -1e-9;
  double cone_fraction = 0.01;     // |f_t| - mu f_n <= this * weight (N)
  double normal_fraction = 0.01;   // f_n >= -this * weight (N)
  double liftoff_fraction = 0.01;  // |f| of a swing foot <= this * weight (N); chosen
  // Per-axis change of a stance force from one knot to the next <= force_rate * dt + this *
  // weight (N), where the spec sets a force_rate; chosen like the other force fractions.
  double force_step_fraction = 0.01;
  // Touchdown impulses use the same fractions times the knot's dt (N s).
};

// Standard gravity used to turn the fractions above into newtons.
inline constexpr double kStandardGravity = 9.81;  // m/s^2

}  // namespace mato::check
