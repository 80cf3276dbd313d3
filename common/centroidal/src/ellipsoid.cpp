#include "mato/centroidal/ellipsoid.hpp"

#include <array>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "mato/core/error.hpp"

namespace mato::centroidal {

double ellipsoid_mass(const Vec3& e, double density) {
  return 4.0 / 3.0 * std::numbers::pi * e.x() * e.y() * e.z() * density;
}

EllipsoidFit fit_ellipsoid(const Mat3& inertia, double mass, const Mat3& near_frame,
                           const Vec3& near_rpy) {
  ensure(mass > 0.0, "equimomental ellipsoid: mass must be positive, got {}", mass);
  ensure(inertia.allFinite(), "equimomental ellipsoid: inertia has non-finite entries");
  const double asymmetry = (inertia - inertia.transpose()).cwiseAbs().maxCoeff();
  ensure(asymmetry <= 1e-9 * std::max(1.0, inertia.cwiseAbs().maxCoeff()),
         "equimomental ellipsoid: inertia is not symmetric (off by {})", asymmetry);
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (inertia + inertia.transpose()));
  const Vec3 moments = eig.eigenvalues();
  ensure(moments.minCoeff() > 0.0,
         "equimomental ellipsoid: inertia is not positive definite (moments {} {} {})", moments[0],
         moments[1], moments[2]);

  // Assign principal axes to the ellipsoid's x, y, z: the right-handed signed permutation of
  // the eigenvectors closest to near_frame.
  const Mat3 V = eig.eigenvectors();
  constexpr std::array<std::array<int, 3>, 6> kPermutations = {
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  double best_score = -std::numeric_limits<double>::infinity();
  Mat3 best_frame = Mat3::Identity();
  Vec3 best_moments = Vec3::Zero();
  for (const auto& perm : kPermutations) {
    for (int signs = 0; signs < 8; ++signs) {
      Mat3 frame;
      for (int c = 0; c < 3; ++c) {
        const double s = (signs >> c) & 1 ? -1.0 : 1.0;
        frame.col(c) = s * V.col(perm[static_cast<std::size_t>(c)]);
      }
      if (frame.determinant() < 0.0) continue;
      const double score = (near_frame.transpose() * frame).trace();
      if (score > best_score) {
        best_score = score;
        best_frame = frame;
        best_moments = Vec3(moments[perm[0]], moments[perm[1]], moments[perm[2]]);
      }
    }
  }
  const double k = 5.0 / (2.0 * mass);
  const Vec3 squares(k * (best_moments[1] + best_moments[2] - best_moments[0]),
                     k * (best_moments[0] + best_moments[2] - best_moments[1]),
                     k * (best_moments[0] + best_moments[1] - best_moments[2]));
  ensure(squares.minCoeff() > 0.0,
         "equimomental ellipsoid: principal moments {} {} {} break the triangle inequality",
         moments[0], moments[1], moments[2]);
  EllipsoidFit fit;
  fit.semi_axes = squares.cwiseSqrt();
  fit.rpy = rpy_from_rotation(best_frame, near_rpy);
  fit.density = mass / ellipsoid_mass(fit.semi_axes, 1.0);
  return fit;
}

double density_from_inertia(const Mat3& inertia, double mass) {
  return fit_ellipsoid(inertia, mass).density;
}

}  // namespace mato::centroidal
