// The semi-axes of a trajectory's equimomental ellipsoids give back each knot's I_crb.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "mato/centroidal/ellipsoid.hpp"
#include "mato/centroidal/rotation.hpp"
#include "mato/model/center_of_mass.hpp"
#include "mato/model/centroidal.hpp"
#include "mato/model/data.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/report/inertia_shape.hpp"

namespace mato::report {
namespace {

TEST(InertiaShape, EllipsoidOfTheSemiAxesHasTheRobotsPrincipalMoments) {
  const model::Robot robot =
      model::load_robot(std::string(MATO_DEPLOY_DIR) + "/robots/mini_cheetah.yaml");
  const double mass = model::total_mass(robot.model);
  motion::Trajectory t;
  for (int k = 0; k < 5; ++k) {
    motion::TrajectoryKnot knot;
    knot.time = 0.01 * k;
    knot.q.tail<kNumJoints>() =
        Eigen::Map<const motion::JointVector>(robot.config.standing_joints.data());
    knot.q[7 + 1] += 0.2 * k;  // FR hip swings: the inertia changes knot to knot
    knot.q[7 + 5] -= 0.3 * k;  // FL knee
    t.knots.push_back(knot);
  }
  const auto axes = equimomental_semi_axes(t, robot.model);
  ASSERT_EQ(axes.size(), 5u);
  model::Data data(robot.model);
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const VecX q = t.knots[k].q;
    const Mat3 inertia = model::composite_inertia_at_com(robot.model, data, q);
    // Principal moments are frame-free: those of the ellipsoid equal the eigenvalues of I_crb.
    Vec3 expected = Eigen::SelfAdjointEigenSolver<Mat3>(inertia).eigenvalues();
    Vec3 moments = centroidal::ellipsoid_principal_moments<double>(axes[k], mass);
    std::sort(moments.data(), moments.data() + 3);
    EXPECT_LT((moments - expected).norm(), 1e-9 * expected.norm()) << "knot " << k;
  }
  EXPECT_GT((axes[4] - axes[0]).norm(), 1e-4);  // the legs moved, the ellipsoid changed
}

}  // namespace
}  // namespace mato::report
