#include "mato/model/impl/centroidal.hxx"

namespace mato::model {

template const MatX& centroidal_momentum_matrix<double>(const Model&, Data&,
                                                        const ConstVecRef<double>&);
template const Vec6& centroidal_momentum<double>(const Model&, Data&, const ConstVecRef<double>&,
                                                 const ConstVecRef<double>&);
template const Vec6& centroidal_momentum_bias<double>(const Model&, Data&,
                                                      const ConstVecRef<double>&,
                                                      const ConstVecRef<double>&);
template const Mat3& composite_inertia_at_com<double>(const Model&, Data&,
                                                      const ConstVecRef<double>&);

}  // namespace mato::model
