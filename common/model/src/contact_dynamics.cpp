#include "mato/model/impl/contact_dynamics.hxx"

namespace mato::model {

template const VecX& contact_dynamics<double>(const Model&, Data&, const ConstVecRef<double>&,
                                              const ConstVecRef<double>&,
                                              const ConstVecRef<double>&,
                                              std::span<const FrameIndex>, const ContactOptions&,
                                              std::span<const Vec3>);
template const VecX& impulse_dynamics<double>(const Model&, Data&, const ConstVecRef<double>&,
                                              const ConstVecRef<double>&,
                                              std::span<const FrameIndex>, double, double);

}  // namespace mato::model
