#include "mato/control/stand.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "mato/control/orientation.hpp"
#include "mato/model/center_of_mass.hpp"

namespace mato::control {

Vec2 support_centroid(const LegVectors& feet, const ContactSet& stance) {
  // Convex hull (monotone chain) of at most four points, then its area centroid.
  std::array<Vec2, kNumLegs> p;
  int n = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (stance[static_cast<std::size_t>(leg)])
      p[static_cast<std::size_t>(n++)] = feet.col(leg).head<2>();
  }
  if (n == 0) return Vec2::Zero();
  Vec2 mean = Vec2::Zero();
  for (int i = 0; i < n; ++i) mean += p[static_cast<std::size_t>(i)];
  mean /= n;
  if (n < 3) return mean;
  std::sort(p.begin(), p.begin() + n, [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  const auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::array<Vec2, 2 * kNumLegs> hull;
  int k = 0;
  for (int i = 0; i < n; ++i) {  // lower
    while (k >= 2 &&
           cross(hull[static_cast<std::size_t>(k - 2)], hull[static_cast<std::size_t>(k - 1)],
                 p[static_cast<std::size_t>(i)]) <= 0)
      --k;
    hull[static_cast<std::size_t>(k++)] = p[static_cast<std::size_t>(i)];
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i) {  // upper
    while (k >= lower &&
           cross(hull[static_cast<std::size_t>(k - 2)], hull[static_cast<std::size_t>(k - 1)],
                 p[static_cast<std::size_t>(i)]) <= 0)
      --k;
    hull[static_cast<std::size_t>(k++)] = p[static_cast<std::size_t>(i)];
  }
  --k;  // the last point repeats the first
  double area = 0.0;
  Vec2 centroid = Vec2::Zero();
  for (int i = 0; i < k; ++i) {
    const Vec2& a = hull[static_cast<std::size_t>(i)];
    const Vec2& b = hull[static_cast<std::size_t>((i + 1) % k)];
    const double w = a.x() * b.y() - b.x() * a.y();
    area += w;
    centroid += w * (a + b);
  }
  if (std::abs(area) < 1e-9) return mean;  // collinear
  return centroid / (3.0 * area);
}

StandReferenceMaker::StandReferenceMaker(const model::Model& model,
                                         std::array<model::FrameIndex, kNumLegs> foot_frames)
    : model_(model), data_(model), kin_(model, foot_frames) {}

double StandReferenceMaker::solve_legs(const LegVectors& footholds, ConfigVector& q) {
  double worst = 0.0;
  for (int iteration = 0; iteration < 20; ++iteration) {
    kin_.update(q);
    worst = 0.0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 error = footholds.col(leg) - kin_.foot(leg);
      worst = std::max(worst, error.norm());
      const Eigen::PartialPivLU<Mat3> lu(kin_.leg_jacobian(leg));
      if (std::abs(lu.determinant()) < 1e-9) continue;  // singular (a straight leg): keep
      Vec3 step = lu.solve(error);
      const double n = step.norm();
      if (n > 0.3) step *= 0.3 / n;  // rad: stay near the start
      q.segment<kJointsPerLeg>(7 + kJointsPerLeg * leg) += step;
    }
    if (worst < 1e-6) break;
  }
  return worst;
}

double StandReferenceMaker::make(const Plan& plan, const ConfigVector& q, ReferencePoint& out) {
  plan.sample(plan.end_time() + 1.0, end_);  // the last knot at rest
  const motion::TrajectoryKnot& last = end_.knot;
  const bool gravity = model_.gravity.norm() > 1e-9;

  out = end_;
  out.plan_time = plan.end_time();
  out.knot.v.setZero();
  out.knot.h.setZero();
  out.knot.tau.setZero();
  out.joint_acceleration.setZero();
  out.knot.forces.setZero();

  kin_.update(q);
  if (!gravity) {
    // Nothing to stand on: the plan's final pose, its CoM where the robot's is.
    const Vec3 com_now = model::center_of_mass(model_, data_, q);
    const Vec3 com_ref = model::center_of_mass(model_, data_, out.knot.q);
    out.knot.q.head<3>() += com_now - com_ref;
    kin_.update(out.knot.q);
    for (int leg = 0; leg < kNumLegs; ++leg) out.knot.feet.col(leg) = kin_.foot(leg);
    out.knot.com = com_now;
    return 0.0;
  }

  // Ground height under the plan's final stance feet (their mean), for feet it had in the air.
  double ground = 0.0;
  int planned_down = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (last.contacts[static_cast<std::size_t>(leg)]) {
      ground += last.feet(2, leg);
      ++planned_down;
    }
  }
  LegVectors footholds;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    footholds.col(leg) = kin_.foot(leg);
    if (last.contacts[static_cast<std::size_t>(leg)]) {
      footholds(2, leg) = last.feet(2, leg);
    } else if (planned_down > 0) {
      footholds(2, leg) = ground / planned_down;
    }
  }
  out.knot.contacts.fill(true);
  out.knot.feet = footholds;
  // The base over the support as the plan's final base was over its footholds.
  const Vec3 shift = footholds.rowwise().mean() - last.feet.rowwise().mean();
  out.knot.q.head<3>() = last.q.head<3>() + shift;
  // The orientation it landed with: levelling a body that rests on three feet needs moments the
  // feet cannot give as a rotation (see the header).
  out.knot.q.segment<4>(3) = q.segment<4>(3).normalized();

  // Joints: Newton on each leg from the plan's last joints (the same leg posture family); the
  // base then moved in xy until the CoM is over the support polygon's centroid, and again.
  const Vec2 centre = support_centroid(footholds, out.knot.contacts);
  double worst = 0.0;
  for (int pass = 0; pass < 6; ++pass) {
    worst = solve_legs(footholds, out.knot.q);
    const Vec3 com = model::center_of_mass(model_, data_, out.knot.q);
    const Vec2 offset = centre - com.head<2>();
    if (offset.norm() < 1e-5) break;
    out.knot.q.head<2>() += offset;
  }
  // Clamped to the joint limits the model has.
  for (int j = 0; j < kNumJoints; ++j) {
    const double lo = model_.lower_position_limit[7 + j], hi = model_.upper_position_limit[7 + j];
    if (std::isfinite(lo) && std::isfinite(hi) && lo < hi)
      out.knot.q[7 + j] = std::clamp(out.knot.q[7 + j], lo, hi);
  }
  kin_.update(out.knot.q);
  for (int leg = 0; leg < kNumLegs; ++leg) out.knot.feet.col(leg) = kin_.foot(leg);
  out.knot.com = model::center_of_mass(model_, data_, out.knot.q);

  // The weight on the feet, no moment about the CoM: least-norm f_z with
  // sum f = m |g|, sum (p - c)_x f = 0, sum (p - c)_y f = 0.
  const double weight = data_.mass * model_.gravity.norm();
  Eigen::Matrix<double, 3, kNumLegs> A;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    A(0, leg) = 1.0;
    A(1, leg) = out.knot.feet(0, leg) - out.knot.com.x();
    A(2, leg) = out.knot.feet(1, leg) - out.knot.com.y();
  }
  const Mat3 AAt = A * A.transpose();
  Eigen::Matrix<double, kNumLegs, 1> fz =
      Eigen::Matrix<double, kNumLegs, 1>::Constant(weight / kNumLegs);
  if (std::abs(AAt.determinant()) > 1e-12)
    fz = A.transpose() * AAt.partialPivLu().solve(Vec3(weight, 0.0, 0.0));
  fz = fz.cwiseMax(0.0);
  const Vec3 up = -model_.gravity.normalized();
  for (int leg = 0; leg < kNumLegs; ++leg) out.knot.forces.col(leg) = fz[leg] * up;
  out.rpy = unwrap_rpy_near(rpy_from_quaternion(out.knot.orientation()), end_.rpy);
  return worst;
}

}  // namespace mato::control
