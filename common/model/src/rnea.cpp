#include "mato/model/impl/rnea.hxx"

namespace mato::model {

template const VecX& rnea<double>(const Model&, Data&, const ConstVecRef<double>&,
                                  const ConstVecRef<double>&, const ConstVecRef<double>&);
template const VecX& rnea<double>(const Model&, Data&, const ConstVecRef<double>&,
                                  const ConstVecRef<double>&, const ConstVecRef<double>&,
                                  std::span<const PointForce>);
template const VecX& nonlinear_effects<double>(const Model&, Data&, const ConstVecRef<double>&,
                                               const ConstVecRef<double>&);
template const VecX& gravity_terms<double>(const Model&, Data&, const ConstVecRef<double>&);

}  // namespace mato::model
