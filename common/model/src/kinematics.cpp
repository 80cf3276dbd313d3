#include "mato/model/impl/kinematics.hxx"

namespace mato::model {

template void forward_kinematics<double>(const Model&, Data&, const ConstVecRef<double>&);
template void forward_kinematics<double>(const Model&, Data&, const ConstVecRef<double>&,
                                         const ConstVecRef<double>&);
template void forward_kinematics<double>(const Model&, Data&, const ConstVecRef<double>&,
                                         const ConstVecRef<double>&, const ConstVecRef<double>&);
template void update_frame_placements<double>(const Model&, Data&);
template SE3 frame_placement<double>(const Model&, const Data&, FrameIndex);
template Motion frame_velocity<double>(const Model&, const Data&, FrameIndex);
template Motion frame_classical_acceleration<double>(const Model&, const Data&, FrameIndex);

}  // namespace mato::model
