#pragma once
// What `mato view` replays: a plan or a flight as frames of world placements of every moving
// body, computed here by mato::model's forward kinematics (the page only draws them), with the
// CoM, the foot centres, the contact forces, the stance flags and, for a plan, the
// equimomental ellipsoid of its I_crb(q). Times are on the view's clock: 0 at the plan's start.
#include <string>
#include <vector>

#include "mato/model/urdf_loader.hpp"
#include "mato/motion/trajectory.hpp"
#include "mato/report/flight_log.hpp"

namespace mato::cli {

struct ViewEllipsoid {
  Vec3 centre = Vec3::Zero();           // the CoM, world, m
  Vec3 semi_axes = Vec3::Zero();        // m
  Quat orientation = Quat::Identity();  // its axes in the world
};

struct ViewFrame {
  double time = 0.0;               // s, view clock
  std::vector<model::SE3> bodies;  // world placement of each body of the model
  Vec3 com = Vec3::Zero();         // world, m
  motion::LegVectors feet = motion::LegVectors::Zero();    // foot frame origins, world, m
  motion::LegVectors forces = motion::LegVectors::Zero();  // on each foot, world, N
  motion::ContactSet contacts{};
  std::optional<ViewEllipsoid> ellipsoid;
};

struct ViewTrack {
  std::string name;               // "plan" or "flight"
  std::string source;             // the file it came from
  std::vector<ViewFrame> frames;  // increasing time
  // Whose semi-axes the ellipsoids have: "cen" (the plan record's CEN solution) or "icrb" (the
  // fit of I_crb(q)); empty without ellipsoids.
  std::string ellipsoid_source;
};

// Every knot of the plan, with its ellipsoid centred at the knot's CoM: the CEN's semi-axes
// when `cen_semi_axes` has one per knot, and then the CEN's orientation gamma when
// `cen_ellipsoid_rpy` has one per knot too (a plan record written before it was stored has
// none: then the orientation of the fit of I_crb(q)); else the fit's semi-axes and orientation.
ViewTrack plan_track(const motion::Trajectory& plan, const model::Robot& robot,
                     const std::string& source, const std::vector<Vec3>& cen_semi_axes = {},
                     const std::vector<Vec3>& cen_ellipsoid_rpy = {});

// The log's samples at plan_start_s + t for t from `from` to `to` (view clock) every `step`
// seconds (the first sample at or after each such time), forces matched by sim time.
struct FlightWindow {
  double plan_start_s = 0.0;  // sim time of the plan's start
  double from = 0.0, to = 0.0, step = 0.01;
};
ViewTrack flight_track(const report::FlightLog& log, const model::Robot& robot,
                       const FlightWindow& window, const std::string& source);

}  // namespace mato::cli
