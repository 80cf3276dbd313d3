#include "mato/model/impl/crba.hxx"

namespace mato::model {

template const MatX& crba<double>(const Model&, Data&, const ConstVecRef<double>&);

}  // namespace mato::model
