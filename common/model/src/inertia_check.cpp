#include "inertia_check.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "mato/core/error.hpp"

namespace mato::model::detail {

void check_link_inertia(const std::string& source, const std::string& link, double mass,
                        const Mat3& inertia) {
  if (!std::isfinite(mass) || !(mass > 0.0)) {
    fail("{}: link '{}': mass {} must be positive (omit <inertial> for a massless frame)", source,
         link, mass);
  }
  if (!inertia.allFinite()) fail("{}: link '{}': inertia has non-finite entries", source, link);
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia);
  Vec3 m = eig.eigenvalues();  // ascending
  const double scale = std::max(m.cwiseAbs().maxCoeff(), 1e-300);
  if (!(m[0] > 1e-12 * scale) || !(m[0] > 0.0)) {
    fail(
        "{}: link '{}': inertia is not positive definite (principal moments {:.6g}, {:.6g}, "
        "{:.6g} kg m^2)",
        source, link, m[0], m[1], m[2]);
  }
  // The largest moment may not exceed the sum of the other two (equality: a flat plate).
  if (m[0] + m[1] < m[2] * (1.0 - 1e-9)) {
    fail(
        "{}: link '{}': principal moments {:.6g}, {:.6g}, {:.6g} kg m^2 violate the triangle "
        "inequality ({:.6g} + {:.6g} < {:.6g}); no rigid body has this inertia",
        source, link, m[0], m[1], m[2], m[0], m[1], m[2]);
  }
}

}  // namespace mato::model::detail
