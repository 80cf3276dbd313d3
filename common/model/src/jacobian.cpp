#include "mato/model/impl/jacobian.hxx"

namespace mato::model {

template void frame_jacobian<double>(const Model&, const Data&, FrameIndex, MatRef<double>);
template void frame_point_jacobian<double>(const Model&, const Data&, FrameIndex, MatRef<double>);
template Vec6 frame_acceleration_bias<double>(const Model&, Data&, const ConstVecRef<double>&,
                                              const ConstVecRef<double>&, FrameIndex);

}  // namespace mato::model
