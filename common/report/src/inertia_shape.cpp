#include "mato/report/inertia_shape.hpp"

#include "mato/centroidal/ellipsoid.hpp"
#include "mato/centroidal/rotation.hpp"
#include "mato/model/center_of_mass.hpp"
#include "mato/model/centroidal.hpp"
#include "mato/model/data.hpp"

namespace mato::report {

std::vector<Vec3> equimomental_semi_axes(const motion::Trajectory& trajectory,
                                         const model::Model& model) {
  model::Data data(model);
  const double mass = model::total_mass(model);
  std::vector<Vec3> axes;
  Mat3 frame = Mat3::Identity();
  Vec3 rpy = Vec3::Zero();
  for (const auto& knot : trajectory.knots) {
    const VecX q = knot.q;
    const Mat3 inertia = model::composite_inertia_at_com(model, data, q);
    const centroidal::EllipsoidFit fit = centroidal::fit_ellipsoid(inertia, mass, frame, rpy);
    axes.push_back(fit.semi_axes);
    rpy = fit.rpy;
    frame = centroidal::rotation_from_rpy(fit.rpy);
  }
  return axes;
}

}  // namespace mato::report
