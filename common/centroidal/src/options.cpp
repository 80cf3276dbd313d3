#include "mato/centroidal/options.hpp"

namespace mato::centroidal {

CentroidalOptions with_motion_limits(const CentroidalOptions& options,
                                     const motion::MotionOptions& motion) {
  CentroidalOptions out = options;
  if (motion.kinematic_box) out.constraints.box_half_extent = *motion.kinematic_box;
  if (motion.max_normal_force) out.constraints.max_normal_force_factor = *motion.max_normal_force;
  return out;
}

}  // namespace mato::centroidal
