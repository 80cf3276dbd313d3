#include "mato/model/impl/center_of_mass.hxx"

namespace mato::model {

template double total_mass<double>(const Model&);
template const Vec3& center_of_mass<double>(const Model&, Data&, const ConstVecRef<double>&);
template const Vec3& center_of_mass<double>(const Model&, Data&, const ConstVecRef<double>&,
                                            const ConstVecRef<double>&);
template const MatX& com_jacobian<double>(const Model&, Data&, const ConstVecRef<double>&);

}  // namespace mato::model
