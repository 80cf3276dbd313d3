#include "mato/dds/convert_consensus.hpp"

#include <cmath>
#include <cstring>

#include "convert_detail.hpp"
#include "mato/dds/convert_plan.hpp"
#include "mato/dds/validate.hpp"

namespace mato::dds {

using namespace detail;

namespace {

// Row-major 3x3 <-> Mat3.
void copy_to(const Mat3& from, double (&to)[9]) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) to[3 * r + c] = from(r, c);
}
Mat3 mat3_of(const double (&from)[9]) {
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = from[3 * r + c];
  return m;
}
using detail::copy_to;

// Bounded text that may be cut (solver messages and reasons are for people, not for parsing).
template <std::size_t N> void assign_cut(char (&field)[N], std::string_view text) {
  assign(field, text.substr(0, N - 1));
}

mato_msg_SolveStats stats_to_msg(const SolveStatsData& s) {
  mato_msg_SolveStats out{};
  out.converged = s.converged;
  out.solver_iterations = static_cast<std::uint32_t>(std::max(0, s.solver_iterations));
  out.solve_time_s = s.solve_time_s;
  out.cost = s.cost;
  out.constraint_violation = s.constraint_violation;
  assign_cut(out.message, s.message);
  return out;
}

SolveStatsData stats_from_msg(const mato_msg_SolveStats& s) {
  return {s.converged,
          static_cast<int>(s.solver_iterations),
          s.solve_time_s,
          s.cost,
          s.constraint_violation,
          std::string(text_of(s.message))};
}

void check_knot_count(std::size_t count, std::string_view what) {
  ensure(count <= mato_msg_MAX_KNOTS, "{} has {} knots, a message holds at most {}", what, count,
         mato_msg_MAX_KNOTS);
}

}  // namespace

Sample<mato_msg_CentroidalReference> to_msg(const CentroidalWork& work) {
  check_knot_count(work.reference.knots.size(), "the centroidal reference");
  Sample<mato_msg_CentroidalReference> sample;
  mato_msg_CentroidalReference& msg = sample.get();
  msg.plan_id = work.plan_id;
  msg.iteration = work.iteration;
  msg.continued = work.continued;
  msg.stats = stats_to_msg(work.stats);
  assign(msg.worker, work.worker, "CentroidalReference.worker");
  assign(msg.planner, work.planner, "CentroidalReference.planner");
  msg.attempt = work.attempt;
  {
    // Move the request's contents (and the ownership of its sequences) into the reference.
    Sample<mato_msg_PlanRequest> request = to_msg(work.spec, work.plan_id);
    msg.request = request.get();
    std::memset(&request.get(), 0, sizeof(mato_msg_PlanRequest));
  }
  assign(msg.request.planner_kind, work.planner_kind, "CentroidalReference.request.planner_kind");
  assign(msg.request.weights, work.weights, "CentroidalReference.request.weights");
  resize(msg.knots, static_cast<std::uint32_t>(work.reference.knots.size()));
  for (std::size_t i = 0; i < work.reference.knots.size(); ++i) {
    const wholebody::CentroidalKnot& in = work.reference.knots[i];
    mato_msg_CentroidalKnot& out = msg.knots._buffer[i];
    out.time_ns = ns_of(in.time);
    copy_to(in.com, out.com);
    copy_to(in.momentum.head<3>(), out.linear_momentum);
    copy_to(in.momentum.tail<3>(), out.angular_momentum);
    copy_to(in.feet, out.foot_position);
    copy_to(in.forces, out.contact_force);
    copy_to(in.contacts, out.in_contact);
    out.orientation[0] = in.orientation.x();
    out.orientation[1] = in.orientation.y();
    out.orientation[2] = in.orientation.z();
    out.orientation[3] = in.orientation.w();
    out.has_ellipsoid_inertia = in.inertia.has_value();
    copy_to(in.inertia.value_or(Mat3::Zero()), out.ellipsoid_inertia);
  }
  return sample;
}

CentroidalWork from_msg(const mato_msg_CentroidalReference& msg) {
  ensure_valid(msg);
  CentroidalWork work;
  work.plan_id = msg.plan_id;
  work.iteration = msg.iteration;
  work.continued = msg.continued;
  work.worker = text_of(msg.worker);
  work.planner = text_of(msg.planner);
  work.attempt = msg.attempt;
  work.stats = stats_from_msg(msg.stats);
  ensure(msg.request.plan_id == msg.plan_id,
         "CentroidalReference.request.plan_id = {} is not the plan_id {}", msg.request.plan_id,
         msg.plan_id);
  try {
    work.spec = from_msg(msg.request);
  } catch (const std::exception& e) {
    fail("CentroidalReference.request: {}", e.what());
  }
  work.planner_kind = text_of(msg.request.planner_kind);
  work.weights = text_of(msg.request.weights);
  work.reference.knots.resize(msg.knots._length);
  for (std::uint32_t i = 0; i < msg.knots._length; ++i) {
    const mato_msg_CentroidalKnot& in = msg.knots._buffer[i];
    wholebody::CentroidalKnot& out = work.reference.knots[i];
    const double* q = in.orientation;
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    ensure(
        std::abs(norm - 1.0) <= kQuaternionTolerance,
        "CentroidalReference.knots[{}].orientation has norm {}, expected a unit quaternion (x y z w)",
        i, norm);
    out.time = seconds_of(in.time_ns);
    out.com = vec3_of(in.com);
    copy_from(in.linear_momentum, out.momentum.head<3>());
    copy_from(in.angular_momentum, out.momentum.tail<3>());
    out.orientation = Quat(q[3], q[0], q[1], q[2]);
    out.feet = legs_of(in.foot_position);
    out.forces = legs_of(in.contact_force);
    out.contacts = contacts_of(in.in_contact);
    if (in.has_ellipsoid_inertia) out.inertia = mat3_of(in.ellipsoid_inertia);
  }
  return work;
}

Sample<mato_msg_WholeBodyReference> to_msg(const WholeBodyAnswer& answer) {
  const std::size_t n = answer.trajectory.size();
  check_knot_count(n, "the whole-body trajectory");
  ensure(!answer.usable || n > 0, "a usable whole-body answer needs a trajectory");
  ensure(
      answer.usable == !answer.feedback.knots.empty(),
      "whole-body answer: the feedback must be present exactly when the answer is usable (usable {}, {} knots)",
      answer.usable, answer.feedback.knots.size());
  ensure(!answer.usable || answer.feedback.knots.size() == n,
         "whole-body answer: {} feedback knots for {} trajectory knots",
         answer.feedback.knots.size(), n);
  Sample<mato_msg_WholeBodyReference> sample;
  mato_msg_WholeBodyReference& msg = sample.get();
  msg.plan_id = answer.plan_id;
  msg.iteration = answer.iteration;
  msg.stats = stats_to_msg(answer.stats);
  assign(msg.worker, answer.worker, "WholeBodyReference.worker");
  ensure(!(answer.usable && answer.declined), "a declined whole-body answer cannot be usable");
  msg.usable = answer.usable;
  msg.attempt = answer.attempt;
  msg.declined = answer.declined;
  assign_cut(msg.reason, answer.reason);
  resize(msg.knots, static_cast<std::uint32_t>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const motion::TrajectoryKnot& in = answer.trajectory.knots[i];
    mato_msg_WholeBodyKnot& out = msg.knots._buffer[i];
    knot_to_msg(in, out);
    if (!answer.usable) continue;
    // The feedback's CoM and momenta travel once, as the trajectory's: they must be the same.
    const centroidal::ReferenceKnot& f = answer.feedback.knots[i];
    ensure(f.com == in.com && f.linear_momentum == in.h.head<3>() &&
               f.angular_momentum == in.h.tail<3>(),
           "whole-body answer: feedback knot {} has a CoM or momentum other than the trajectory's",
           i);
    copy_to(f.feet, out.foothold);
    copy_to(f.inertia, out.crb_inertia);
  }
  return sample;
}

WholeBodyAnswer from_msg(const mato_msg_WholeBodyReference& msg) {
  ensure_valid(msg);
  WholeBodyAnswer answer;
  answer.plan_id = msg.plan_id;
  answer.iteration = msg.iteration;
  answer.worker = text_of(msg.worker);
  answer.stats = stats_from_msg(msg.stats);
  answer.usable = msg.usable;
  answer.attempt = msg.attempt;
  answer.declined = msg.declined;
  answer.reason = text_of(msg.reason);
  answer.trajectory.knots.resize(msg.knots._length);
  if (msg.usable) answer.feedback.knots.resize(msg.knots._length);
  for (std::uint32_t i = 0; i < msg.knots._length; ++i) {
    const mato_msg_WholeBodyKnot& in = msg.knots._buffer[i];
    motion::TrajectoryKnot& out = answer.trajectory.knots[i];
    knot_from_msg(in, out);
    if (!msg.usable) continue;
    centroidal::ReferenceKnot& f = answer.feedback.knots[i];
    f.com = out.com;
    f.linear_momentum = out.h.head<3>();
    f.angular_momentum = out.h.tail<3>();
    f.feet = legs_of(in.foothold);
    f.inertia = mat3_of(in.crb_inertia);
  }
  return answer;
}

}  // namespace mato::dds
