#include "view_tracks.hpp"

#include <algorithm>
#include <cmath>

#include "mato/centroidal/ellipsoid.hpp"
#include "mato/centroidal/rotation.hpp"
#include "mato/core/error.hpp"
#include "mato/model/center_of_mass.hpp"
#include "mato/model/centroidal.hpp"
#include "mato/model/data.hpp"
#include "mato/model/kinematics.hpp"

namespace mato::cli {
namespace {

// Forward kinematics of one configuration into a frame.
class Poser {
 public:
  explicit Poser(const model::Robot& robot) : robot_(robot), data_(robot.model) {}

  ViewFrame pose(double time, const VecX& q) {
    ViewFrame f;
    f.time = time;
    model::forward_kinematics(robot_.model, data_, q);
    f.bodies = data_.oMi;
    f.com = model::center_of_mass(robot_.model, data_, q);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      f.feet.col(leg) = model::frame_placement(robot_.model, data_,
                                               robot_.foot_frames[static_cast<std::size_t>(leg)])
                            .translation;
    }
    return f;
  }

  // The solid ellipsoid with the robot's mass and I_crb(q) (centroidal::fit_ellipsoid), its
  // axes kept near the previous knot's so that it does not flip between frames.
  ViewEllipsoid ellipsoid(const VecX& q) {
    const Mat3 inertia = model::composite_inertia_at_com(robot_.model, data_, q);
    const centroidal::EllipsoidFit fit =
        centroidal::fit_ellipsoid(inertia, model::total_mass(robot_.model), near_frame_, near_rpy_);
    near_rpy_ = fit.rpy;
    near_frame_ = centroidal::rotation_from_rpy(fit.rpy);
    return {data_.com, fit.semi_axes, Quat(near_frame_)};
  }

 private:
  const model::Robot& robot_;
  model::Data data_;
  Mat3 near_frame_ = Mat3::Identity();
  Vec3 near_rpy_ = Vec3::Zero();
};

}  // namespace

ViewTrack plan_track(const motion::Trajectory& plan, const model::Robot& robot,
                     const std::string& source, const std::vector<Vec3>& cen_semi_axes,
                     const std::vector<Vec3>& cen_ellipsoid_rpy) {
  ensure(!plan.empty(), "plan '{}' has no knots", source);
  Poser poser(robot);
  const bool cen = cen_semi_axes.size() == plan.size();
  const bool cen_orientation = cen && cen_ellipsoid_rpy.size() == plan.size();
  ViewTrack track{"plan", source, {}, cen ? "cen" : "icrb"};
  const double t0 = plan.start_time();
  for (std::size_t k = 0; k < plan.size(); ++k) {
    const motion::TrajectoryKnot& knot = plan.knots[k];
    const VecX q = knot.q;
    ViewFrame f = poser.pose(knot.time - t0, q);
    f.forces = knot.forces;
    f.contacts = knot.contacts;
    f.ellipsoid = poser.ellipsoid(q);
    if (cen) f.ellipsoid->semi_axes = cen_semi_axes[k];
    if (cen_orientation)
      f.ellipsoid->orientation = Quat(centroidal::rotation_from_rpy(cen_ellipsoid_rpy[k]));
    track.frames.push_back(std::move(f));
  }
  return track;
}

ViewTrack flight_track(const report::FlightLog& log, const model::Robot& robot,
                       const FlightWindow& window, const std::string& source) {
  ensure(!log.samples.empty(), "sim log '{}' has no samples", source);
  ensure(window.step > 0.0 && window.to >= window.from, "flight window [{}, {}] step {} is empty",
         window.from, window.to, window.step);
  Poser poser(robot);
  ViewTrack track{"flight", source, {}, ""};
  std::size_t i = 0;
  const int count =
      static_cast<int>(std::floor((window.to - window.from) / window.step + 1e-9)) + 1;
  for (int k = 0; k < count; ++k) {
    const double sim_time = window.plan_start_s + window.from + k * window.step;
    while (i < log.samples.size() && log.samples[i].time < sim_time - 1e-9) ++i;
    if (i == log.samples.size()) break;
    if (!track.frames.empty() &&
        track.frames.back().time >= log.samples[i].time - window.plan_start_s)
      continue;
    const report::FlightSample& s = log.samples[i];
    ViewFrame f = poser.pose(s.time - window.plan_start_s, s.q);
    f.contacts = s.contacts;
    f.forces = s.forces;
    track.frames.push_back(std::move(f));
  }
  ensure(!track.frames.empty(),
         "sim log '{}' has no sample in the view's window (sim time {} to {} s)", source,
         window.plan_start_s + window.from, window.plan_start_s + window.to);
  return track;
}

}  // namespace mato::cli
