#pragma once
// Dynamics with rigid point contacts at frames (e.g. the feet), all in the world frame.
//
// contact_dynamics solves, in one factorisation, the KKT system
//   [M  J^T] [ ddq     ]   [ tau - h                                   ]
//   [J   0 ] [ -lambda ] = [ -dJ/dt v - kd J v - kp (p - p_anchor)      ]
// where J stacks the 3 x nv point Jacobians of the contact frames, lambda the contact forces
// (3 per contact, world, acting on the robot) and kd, kp are optional Baumgarte gains.
// It uses the tree-sparse M = L^T D L and the Schur complement J M^-1 J^T (dense Cholesky).
//
// impulse_dynamics solves, at a touchdown,
//   [M  J^T] [ v_plus  ]   [ M v_minus             ]
//   [J   0 ] [ -Lambda ] = [ -e J v_minus           ]   (e = restitution, 0 = plastic)
//
// Results: data.ddq or data.dq_after, and data.contact_forces() (3 per contact, in the order
// given). A rank-deficient contact Jacobian (e.g. a straight leg) makes J M^-1 J^T singular:
// this throws mato::Error unless `regularization` (added to its diagonal) is positive.
#include <span>

#include "mato/model/fwd.hpp"

namespace mato::model {

struct ContactOptions {
  double baumgarte_velocity = 0.0;  // kd, 1/s
  double baumgarte_position = 0.0;  // kp, 1/s^2 (needs anchors)
  double regularization = 0.0;      // added to the diagonal of J M^-1 J^T
};

// anchors: world positions the contacts are held at (used only when baumgarte_position != 0;
// then one per contact).
template <typename S>
const VecXT<S>& contact_dynamics(const ModelTpl<S>& model, DataTpl<S>& data,
                                 const ConstVecRef<S>& q, const ConstVecRef<S>& v,
                                 const ConstVecRef<S>& tau, std::span<const FrameIndex> contacts,
                                 const ContactOptions& options = {},
                                 std::span<const Vec3T<Scalar<S>>> anchors = {});

template <typename S>
const VecXT<S>& impulse_dynamics(const ModelTpl<S>& model, DataTpl<S>& data,
                                 const ConstVecRef<S>& q, const ConstVecRef<S>& v_minus,
                                 std::span<const FrameIndex> contacts, double restitution = 0.0,
                                 double regularization = 0.0);

}  // namespace mato::model
