#include "mato/centroidal/reference.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "mato/centroidal/problem.hpp"
#include "mato/core/error.hpp"
#include "mato/model/algorithms.hpp"

namespace mato::centroidal {

WholeBodyReference reference_from_trajectory(const motion::Trajectory& trajectory,
                                             const model::Robot& robot,
                                             const motion::Terrain& terrain) {
  WholeBodyReference reference;
  model::Data data(robot.model);
  const double radius = robot.config.foot_radius;
  for (const motion::TrajectoryKnot& knot : trajectory.knots) {
    ReferenceKnot ref;
    ref.com = knot.com;
    ref.linear_momentum = knot.linear_momentum();
    ref.angular_momentum = knot.angular_momentum();
    for (int j = 0; j < kNumLegs; ++j) {
      const Vec3 centre = knot.feet.col(j);
      ref.feet.col(j) = centre - radius * terrain.normal(centre.x(), centre.y());
    }
    const VecX q = knot.q;
    ref.inertia = model::composite_inertia_at_com(robot.model, data, q);
    reference.knots.push_back(ref);
  }
  return reference;
}

void check_reference(const WholeBodyReference& reference, const CentroidalProblem& problem) {
  ensure(static_cast<int>(reference.knots.size()) == problem.knots,
         "whole-body reference for '{}' has {} knots, the centroidal problem {}", problem.spec.name,
         reference.knots.size(), problem.knots);
  for (std::size_t k = 0; k < reference.knots.size(); ++k) {
    const ReferenceKnot& ref = reference.knots[k];
    const bool finite = ref.com.allFinite() && ref.linear_momentum.allFinite() &&
                        ref.angular_momentum.allFinite() && ref.feet.allFinite() &&
                        ref.inertia.allFinite();
    ensure(finite, "whole-body reference knot {}: non-finite entries", k);
    const double scale = std::max(1e-12, ref.inertia.cwiseAbs().maxCoeff());
    ensure((ref.inertia - ref.inertia.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * scale,
           "whole-body reference knot {}: inertia is not symmetric", k);
    ensure(Eigen::LLT<Mat3>(ref.inertia).info() == Eigen::Success,
           "whole-body reference knot {}: inertia is not positive definite", k);
    // Every rigid body's principal moments satisfy I1 + I2 >= I3 (the equimomental ellipsoid
    // needs it strictly: its squared semi-axes are 5/(2m) (I1 + I2 - I3) and so on).
    const Vec3 moments =
        Eigen::SelfAdjointEigenSolver<Mat3>(ref.inertia).eigenvalues();  // ascending
    ensure(
        moments[0] + moments[1] > moments[2],
        "whole-body reference knot {}: inertia has principal moments {:.4g}, {:.4g}, {:.4g}, which break the "
        "triangle inequality (no rigid body has them)",
        k, moments[0], moments[1], moments[2]);
  }
}

}  // namespace mato::centroidal
