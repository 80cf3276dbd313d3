#include "mato/model/impl/configuration.hxx"

#include <numbers>

namespace mato::model {

template QuatT<double> base_quaternion<double>(const Model&, const ConstVecRef<double>&);
template VecX neutral<double>(const Model&);
template void integrate<double>(const Model&, const ConstVecRef<double>&,
                                const ConstVecRef<double>&, const double&, VecRef<double>);
template VecX integrate<double>(const Model&, const ConstVecRef<double>&,
                                const ConstVecRef<double>&, const double&);
template void difference<double>(const Model&, const ConstVecRef<double>&,
                                 const ConstVecRef<double>&, VecRef<double>);
template VecX difference<double>(const Model&, const ConstVecRef<double>&,
                                 const ConstVecRef<double>&);
template void normalize<double>(const Model&, VecRef<double>);

VecX random_configuration(const Model& model, std::mt19937& rng, double base_box) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  VecX q = neutral(model);
  for (int k = 0; k < 3; ++k) q[k] = base_box * (2.0 * unit(rng) - 1.0);
  // Uniform rotation (Shoemake): three uniforms -> unit quaternion.
  const double u1 = unit(rng), u2 = unit(rng), u3 = unit(rng);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double two_pi = 2.0 * std::numbers::pi;
  q[3] = a * std::sin(two_pi * u2);
  q[4] = a * std::cos(two_pi * u2);
  q[5] = b * std::sin(two_pi * u3);
  q[6] = b * std::cos(two_pi * u3);
  for (int i = 7; i < model.nq; ++i) {
    double lo = model.lower_position_limit[i];
    double hi = model.upper_position_limit[i];
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
      lo = -std::numbers::pi;
      hi = std::numbers::pi;
    }
    q[i] = lo + (hi - lo) * unit(rng);
  }
  return q;
}

}  // namespace mato::model
