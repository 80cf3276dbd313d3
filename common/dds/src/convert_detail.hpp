#pragma once
// Copies between Eigen vectors and the fixed arrays of the generated types, and the time
// conversions used by every convert_*.cpp.
#include <cstdint>

#include "mato/core/clock.hpp"
#include "mato/core/types.hpp"
#include "mato/motion/legs.hpp"
#include "mato/motion/trajectory.hpp"
#include "mato/msg/common.h"

namespace mato::dds::detail {

// Exact for whole nanoseconds: the quotient of two exact doubles is correctly rounded, which
// multiplying by the inexact 1e-9 is not.
inline double seconds_of(std::int64_t ns) { return static_cast<double>(ns) / 1e9; }
inline std::int64_t ns_of(double seconds) { return to_nanoseconds(seconds); }

template <typename Derived, std::size_t N>
void copy_to(const Eigen::MatrixBase<Derived>& from, double (&to)[N]) {
  static_assert(Derived::SizeAtCompileTime == static_cast<int>(N));
  for (std::size_t i = 0; i < N; ++i) to[i] = from[static_cast<Eigen::Index>(i)];
}

template <std::size_t N, typename Derived>
void copy_from(const double (&from)[N], Eigen::MatrixBase<Derived>& to) {
  static_assert(Derived::SizeAtCompileTime == static_cast<int>(N));
  for (std::size_t i = 0; i < N; ++i) to[static_cast<Eigen::Index>(i)] = from[i];
}
template <std::size_t N, typename Derived>
void copy_from(const double (&from)[N], Eigen::MatrixBase<Derived>&& to) {
  copy_from(from, to);
}

inline Vec3 vec3_of(const double (&v)[3]) { return Vec3(v[0], v[1], v[2]); }

// Column j of a 3 x 4 per-leg matrix <-> element j of a Vec3[4].
inline void copy_to(const motion::LegVectors& from, double (&to)[kNumLegs][3]) {
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int i = 0; i < 3; ++i) to[leg][i] = from(i, leg);
}
inline motion::LegVectors legs_of(const double (&from)[kNumLegs][3]) {
  motion::LegVectors out;
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int i = 0; i < 3; ++i) out(i, leg) = from[leg][i];
  return out;
}

inline void copy_to(const motion::ContactSet& from, bool (&to)[kNumLegs]) {
  for (int leg = 0; leg < kNumLegs; ++leg) to[leg] = from[static_cast<std::size_t>(leg)];
}
inline motion::ContactSet contacts_of(const bool (&from)[kNumLegs]) {
  motion::ContactSet out{};
  for (int leg = 0; leg < kNumLegs; ++leg) out[static_cast<std::size_t>(leg)] = from[leg];
  return out;
}

// Base and joints of (q, v, tau) into common.idl's BaseState and JointState, and back.
inline void pack(const motion::ConfigVector& q, const motion::VelocityVector& v,
                 const motion::JointVector& tau, mato_msg_BaseState& base,
                 mato_msg_JointState& joints) {
  copy_to(q.head<3>(), base.position);
  copy_to(q.segment<4>(3), base.orientation);
  copy_to(v.head<3>(), base.linear_velocity);
  copy_to(v.segment<3>(3), base.angular_velocity);
  copy_to(q.tail<kNumJoints>(), joints.position);
  copy_to(v.tail<kNumJoints>(), joints.velocity);
  copy_to(tau, joints.effort);
}
inline void unpack(const mato_msg_BaseState& base, const mato_msg_JointState& joints,
                   motion::ConfigVector& q, motion::VelocityVector& v, motion::JointVector& tau) {
  copy_from(base.position, q.head<3>());
  copy_from(base.orientation, q.segment<4>(3));
  copy_from(joints.position, q.tail<kNumJoints>());
  copy_from(base.linear_velocity, v.head<3>());
  copy_from(base.angular_velocity, v.segment<3>(3));
  copy_from(joints.velocity, v.tail<kNumJoints>());
  copy_from(joints.effort, tau);
}

// A motion::TrajectoryKnot <-> an IDL knot that carries one: TrajectoryKnot, and the
// WholeBodyKnot (which adds its own fields). The fields have the same names in both.
template <typename MsgKnot> void knot_to_msg(const motion::TrajectoryKnot& in, MsgKnot& out) {
  out.time_ns = ns_of(in.time);
  pack(in.q, in.v, in.tau, out.base, out.joints);
  copy_to(in.forces, out.contact_force);
  copy_to(in.h.head<3>(), out.linear_momentum);
  copy_to(in.h.tail<3>(), out.angular_momentum);
  copy_to(in.com, out.com);
  copy_to(in.feet, out.foot_position);
  copy_to(in.contacts, out.in_contact);
}

template <typename MsgKnot> void knot_from_msg(const MsgKnot& in, motion::TrajectoryKnot& out) {
  out.time = seconds_of(in.time_ns);
  unpack(in.base, in.joints, out.q, out.v, out.tau);
  out.forces = legs_of(in.contact_force);
  copy_from(in.linear_momentum, out.h.head<3>());
  copy_from(in.angular_momentum, out.h.tail<3>());
  out.com = vec3_of(in.com);
  out.feet = legs_of(in.foot_position);
  out.contacts = contacts_of(in.in_contact);
}

}  // namespace mato::dds::detail
