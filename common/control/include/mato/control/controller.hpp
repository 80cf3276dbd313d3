#pragma once
// One interface, three controllers (selected by configuration, config.hpp):
//   centroidal_mpc  the paper's full-centroidal MPC + inverse dynamics + joint PD on the plan
//   convex_mpc      the original convex MPC (stance forces) + Cartesian PD for swing feet
//   joint_pd        a pure joint PD tracker of the plan
// All three follow the plan through the touchdown handler's clocks; after the plan,
// centroidal_mpc balances the robot on its stand (stand()). compute() runs every
// control tick and never allocates; a controller that cannot produce a trustworthy command
// (e.g. its QP failed) says so in ControlOutput::ok, and the supervisor falls back.
#include <cstdint>

#include "mato/control/plan.hpp"
#include "mato/control/reference_clock.hpp"
#include "mato/control/types.hpp"
#include "mato/qp/result.hpp"

namespace mato::control {

struct ControlOutput {
  JointCommand command;
  bool ok = true;
  const char* problem = "";                   // why not ok (static text)
  bool solved = false;                        // an MPC was solved in this tick
  qp::Status qp_status = qp::Status::Solved;  // of the last solve
  int qp_iterations = 0;
  double solve_time = 0.0;  // s, of the last solve (sample + linearize + condense + QP)
  ReferenceClock clock;     // where on the plan the command came from
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual const char* name() const = 0;
  // The plan becomes active; its time 0 is the first compute() with t = 0. The plan must
  // outlive the tracking (the supervisor holds it).
  virtual void start(const Plan& plan) = 0;
  // One control tick at plan time t.
  virtual void compute(double t, const RobotState& state, ControlOutput& out) = 0;
  // The plan is over: from the next compute() on, balance the robot in place on the stand made
  // from the plan's end and `state` (stand.hpp), until the next start(); compute()'s t then only
  // paces the re-solves. False: this controller has no stand of its own, and the supervisor's
  // joint PD stand takes over. Never allocates.
  virtual bool stand(const RobotState& state) {
    (void)state;
    return false;
  }
};

}  // namespace mato::control
