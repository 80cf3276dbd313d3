#include "mato/model/impl/forward_dynamics.hxx"

namespace mato::model {

template const VecX& forward_dynamics<double>(const Model&, Data&, const ConstVecRef<double>&,
                                              const ConstVecRef<double>&,
                                              const ConstVecRef<double>&);

}  // namespace mato::model
