#include "mato/motion/residuals.hpp"

#include <cmath>

#include "mato/core/error.hpp"

namespace mato::motion {

double accumulated_error(std::span<const Vec3> a, std::span<const Vec3> b) {
  ensure(a.size() == b.size(), "accumulated_error: {} knots against {}", a.size(), b.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) sum += (a[k] - b[k]).norm();
  return sum;
}

double accumulated_error(std::span<const LegVectors> a, std::span<const LegVectors> b) {
  ensure(a.size() == b.size(), "accumulated_error: {} knots against {}", a.size(), b.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) sum += (a[k] - b[k]).colwise().norm().sum();
  return sum;
}

namespace {

void check_same_grid(const Trajectory& cen, const Trajectory& wbd) {
  ensure(cen.size() == wbd.size(), "consensus residuals: CEN trajectory has {} knots, WBD has {}",
         cen.size(), wbd.size());
  for (std::size_t k = 0; k < cen.size(); ++k) {
    const double tc = cen.knots[k].time;
    const double tw = wbd.knots[k].time;
    ensure(std::abs(tc - tw) <= 1e-9,
           "consensus residuals: knot {} is at t = {} s in CEN but {} s in WBD", k, tc, tw);
  }
}

template <typename Field>
double accumulate(const Trajectory& cen, const Trajectory& wbd, Field field) {
  check_same_grid(cen, wbd);
  double sum = 0.0;
  for (std::size_t k = 0; k < cen.size(); ++k) sum += field(cen.knots[k], wbd.knots[k]);
  return sum;
}

}  // namespace

double com_residual(const Trajectory& cen, const Trajectory& wbd) {
  return accumulate(cen, wbd, [](const TrajectoryKnot& a, const TrajectoryKnot& b) {
    return (a.com - b.com).norm();
  });
}

double ee_residual(const Trajectory& cen, const Trajectory& wbd) {
  return accumulate(cen, wbd, [](const TrajectoryKnot& a, const TrajectoryKnot& b) {
    return (a.feet - b.feet).colwise().norm().sum();
  });
}

double am_residual(const Trajectory& cen, const Trajectory& wbd) {
  return accumulate(cen, wbd, [](const TrajectoryKnot& a, const TrajectoryKnot& b) {
    return (a.angular_momentum() - b.angular_momentum()).norm();
  });
}

double orientation_residual(const Trajectory& cen, const Trajectory& wbd) {
  return accumulate(cen, wbd, [](const TrajectoryKnot& a, const TrajectoryKnot& b) {
    return a.orientation().angularDistance(b.orientation());
  });
}

ConsensusResiduals consensus_residuals(const Trajectory& cen, const Trajectory& wbd) {
  return ConsensusResiduals{com_residual(cen, wbd), ee_residual(cen, wbd), am_residual(cen, wbd),
                            orientation_residual(cen, wbd),
                            0.0};  // inertia: consensus::inertia_residual's, needs the robot
}

}  // namespace mato::motion
