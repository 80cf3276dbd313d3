// The MPC's QP solution equals Ipopt's on the same problem. Ipopt gets the problem in its
// uncondensed (sparse) form, built here independently of the controller's condensing: the
// states x[1..N] are variables too, tied by x[i+1] = H~ x[i] + G~ u[i] with H~, G~ from a
// general matrix exponential, and the cost is written on states and inputs directly. Both
// must find the same inputs, with friction, force and acceleration bounds active.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <unsupported/Eigen/MatrixFunctions>

#include "mato/control/centroidal_mpc.hpp"
#include "mato/control/orientation.hpp"
#include "test_support.hpp"

namespace mato::control {
namespace {

using namespace layout;
using Ipopt::Index;
using Ipopt::Number;

// minimize sum_i |x_i - xr_i|^2_Q + |u_i - ur_i|^2_R  s.t.  dynamics, row bounds, variable bounds.
struct SparseMpc {
  int n = 0;     // horizon
  MatX dyn;      // (39 N) x (63 N): [dynamics wrt u | wrt x]
  VecX dyn_rhs;  // H~_0 x0 for the first step, 0 after
  MatX rows;     // inequality rows on the u variables
  VecX row_lo, row_hi;
  VecX var_lo, var_hi;  // 63 N
  VecX weight, target;  // diagonal cost on all variables
  int nu() const { return kInputSize * n; }
  int nz() const { return (kInputSize + kStateSize) * n; }
};

constexpr double kIpoptInf = 1e20;
double ip(double b) { return std::isinf(b) ? (b > 0 ? kIpoptInf : -kIpoptInf) : b; }

class SparseMpcNlp final : public Ipopt::TNLP {
 public:
  SparseMpcNlp(const SparseMpc& p, VecX& solution, bool& ok) : p_(p), solution_(solution), ok_(ok) {
    full_ = MatX::Zero(p.dyn.rows() + p.rows.rows(), p.nz());
    full_.topRows(p.dyn.rows()) = p.dyn;
    full_.bottomLeftCorner(p.rows.rows(), p.nu()) = p.rows;
    for (Index c = 0; c < full_.cols(); ++c)
      for (Index r = 0; r < full_.rows(); ++r)
        if (full_(r, c) != 0.0) nz_.push_back({r, c});
  }
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = p_.nz();
    m = static_cast<Index>(full_.rows());
    nnz_jac = static_cast<Index>(nz_.size());
    nnz_h = n;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) {
      xl[i] = ip(p_.var_lo[i]);
      xu[i] = ip(p_.var_hi[i]);
    }
    const Index nd = static_cast<Index>(p_.dyn.rows());
    for (Index i = 0; i < m; ++i) {
      if (i < nd) {
        gl[i] = gu[i] = p_.dyn_rhs[i];
      } else {
        gl[i] = ip(p_.row_lo[i - nd]);
        gu[i] = ip(p_.row_hi[i - nd]);
      }
    }
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    for (Index i = 0; i < n; ++i) x[i] = 0.0;
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = 0;
    for (Index i = 0; i < n; ++i) f += p_.weight[i] * (x[i] - p_.target[i]) * (x[i] - p_.target[i]);
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    for (Index i = 0; i < n; ++i) g[i] = 2 * p_.weight[i] * (x[i] - p_.target[i]);
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    const Eigen::Map<const VecX> z(x, n);
    Eigen::Map<VecX>(g, m) = full_ * z;
    return true;
  }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index* ir, Index* jc,
                  Number* values) override {
    for (std::size_t k = 0; k < nz_.size(); ++k) {
      if (values == nullptr) {
        ir[k] = nz_[k].first;
        jc[k] = nz_[k].second;
      } else {
        values[k] = full_(nz_[k].first, nz_[k].second);
      }
    }
    return true;
  }
  bool eval_h(Index n, const Number*, bool, Number sigma, Index, const Number*, bool, Index,
              Index* ir, Index* jc, Number* values) override {
    for (Index i = 0; i < n; ++i) {
      if (values == nullptr) {
        ir[i] = jc[i] = i;
      } else {
        values[i] = 2 * sigma * p_.weight[i];
      }
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    ok_ = status == Ipopt::SUCCESS;
    solution_ = Eigen::Map<const VecX>(x, n);
  }

 private:
  const SparseMpc& p_;
  VecX& solution_;
  bool& ok_;
  MatX full_;
  std::vector<std::pair<Index, Index>> nz_;
};

VecX solve_with_ipopt(const SparseMpc& p) {
  VecX z;
  bool ok = false;
  Ipopt::SmartPtr<Ipopt::TNLP> nlp = new SparseMpcNlp(p, z, ok);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", 1e-12);
  app->Options()->SetStringValue("hessian_constant", "yes");
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  app->Options()->SetIntegerValue("max_iter", 500);
  EXPECT_EQ(app->Initialize(), Ipopt::Solve_Succeeded);
  app->OptimizeTNLP(nlp);
  EXPECT_TRUE(ok) << "Ipopt did not converge";
  return z;
}

// The sparse problem for a plan, clock time t and robot state, from first principles.
SparseMpc sparse_problem(const CentroidalMpcSettings& s, const Plan& plan, double t,
                         const ConfigVector& q, const VelocityVector& v) {
  const model::Robot& robot = testing::mini_cheetah();
  model::Data data(robot.model);
  const int n = s.horizon, nx = kStateSize, nu = kInputSize;
  SparseMpc p;
  p.n = n;
  p.dyn = MatX::Zero(nx * n, (nx + nu) * n);
  p.dyn_rhs = VecX::Zero(nx * n);
  p.rows = MatX::Zero(5 * kNumLegs * n, nu * n);
  p.row_lo = VecX::Constant(p.rows.rows(), -std::numeric_limits<double>::infinity());
  p.row_hi = VecX::Constant(p.rows.rows(), std::numeric_limits<double>::infinity());
  p.var_lo = VecX::Constant(p.nz(), -std::numeric_limits<double>::infinity());
  p.var_hi = VecX::Constant(p.nz(), std::numeric_limits<double>::infinity());
  p.weight = VecX::Zero(p.nz());
  p.target = VecX::Zero(p.nz());

  ReferencePoint ref;
  plan.sample(t, ref);
  CentroidalState x0;
  centroidal_state(robot.model, data, q, v, ref.rpy, x0);
  const CentroidalState Q = s.state_weights();
  const CentroidalInput R = s.input_weights();
  for (int i = 0; i < n; ++i) {
    plan.sample(t + i * s.time_step, ref);
    StepLinearization lin;
    linearize(robot.model, data, ref.knot.q, ref.rpy, ref.knot.feet, lin);
    MatX H, G;
    continuous_dynamics(lin, H, G);
    MatX M = MatX::Zero(nx + nu, nx + nu);
    M.topLeftCorner(nx, nx) = H * s.time_step;
    M.topRightCorner(nx, nu) = G * s.time_step;
    const MatX E = M.exp();
    // x[i+1] - H~ x[i] - G~ u[i] = (i == 0 ? H~ x0 : 0)
    const int row = nx * i, ucol = nu * i, xcol = nu * n + nx * i;
    p.dyn.block(row, xcol, nx, nx).setIdentity();
    p.dyn.block(row, ucol, nx, nu) = -E.topRightCorner(nx, nu);
    if (i == 0) {
      p.dyn_rhs.segment(row, nx) = E.topLeftCorner(nx, nx) * x0;
    } else {
      p.dyn.block(row, xcol - nx, nx, nx) = -E.topLeftCorner(nx, nx);
    }
    // Input cost and bounds.
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int var = ucol + 3 * leg;
      const int r = 5 * kNumLegs * i + 5 * leg;
      if (!ref.knot.contacts[static_cast<std::size_t>(leg)]) {
        p.var_lo.segment<3>(var).setZero();
        p.var_hi.segment<3>(var).setZero();
        continue;
      }
      p.target.segment<3>(var) = ref.knot.forces.col(leg);
      const double mu = s.friction;
      p.rows.block<5, 3>(r, var) << 1, 0, -mu, -1, 0, -mu, 0, 1, -mu, 0, -1, -mu, 0, 0, 1;
      p.row_hi.segment<4>(r).setZero();
      p.row_lo[r + 4] = s.min_normal_force;
      p.row_hi[r + 4] =
          std::max(s.max_normal_force, ref.knot.forces(2, leg));  // or the plan's push
    }
    p.target.segment<kNumJoints>(ucol + kJointAcceleration) = ref.joint_acceleration;
    p.var_lo.segment<kNumJoints>(ucol + kJointAcceleration).setConstant(-s.max_joint_acceleration);
    p.var_hi.segment<kNumJoints>(ucol + kJointAcceleration).setConstant(s.max_joint_acceleration);
    p.weight.segment(ucol, nu) = R;
    // State cost on x[i+1].
    ReferencePoint next;
    plan.sample(t + (i + 1) * s.time_step, next);
    CentroidalState xr;
    xr << next.knot.h, next.knot.q.head<3>(), next.rpy, next.knot.q.tail<kNumJoints>(),
        next.knot.v.tail<kNumJoints>(), robot.model.gravity;
    p.weight.segment(xcol, nx) = Q;
    p.target.segment(xcol, nx) = xr;
  }
  return p;
}

struct Case {
  const char* name;
  int horizon;
  bool swing_leg;
};

class MpcVersusIpopt : public ::testing::TestWithParam<Case> {};

TEST_P(MpcVersusIpopt, SameInputs) {
  const Case c = GetParam();
  const model::Robot& robot = testing::mini_cheetah();
  motion::Trajectory traj =
      testing::standing_trajectory(robot, testing::standing_configuration(robot), 0.5, 0.01);
  if (c.swing_leg) {
    for (auto& k : traj.knots) {
      if (k.time > 0.015) {
        k.contacts[0] = false;
        k.forces.col(0).setZero();
      }
    }
  }
  const Plan plan = testing::make_plan(traj);

  CentroidalMpcSettings s;
  s.horizon = c.horizon;
  s.friction = 0.3;
  s.max_normal_force = 40.0;  // the weight is ~87 N: some feet must hit the bound
  s.max_joint_acceleration = 30.0;
  CentroidalMpc mpc(robot.model, robot.foot_frames, s);

  // A robot pushed away from the plan: shifted, turned, moving, joints off.
  ConfigVector q = testing::standing_configuration(robot, Vec3(0.05, -0.04, 0.15), 0.27);
  q.head<2>() << 0.03, -0.02;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int j = 0; j < kNumJoints; ++j) q[7 + j] += 0.1 * u(rng);
  VelocityVector v;
  for (int i = 0; i < v.size(); ++i) v[i] = 0.5 * u(rng);

  const double t = 0.01;
  ASSERT_EQ(mpc.solve(plan, ReferenceClock::uniform(t), q, v), qp::Status::Solved);
  EXPECT_GT(mpc.result().active.count(), 0) << "the case should have active inequalities";

  const SparseMpc sparse = sparse_problem(s, plan, t, q, v);
  const VecX z = solve_with_ipopt(sparse);
  const VecX u_ipopt = z.head(sparse.nu());
  const VecX& u_mpc = mpc.solution();
  const double scale = 1.0 + u_ipopt.cwiseAbs().maxCoeff();
  EXPECT_LT((u_mpc - u_ipopt).cwiseAbs().maxCoeff(), 1e-5 * scale)
      << "max |u| " << u_ipopt.cwiseAbs().maxCoeff() << "\nmpc   " << u_mpc.head(24).transpose()
      << "\nipopt " << u_ipopt.head(24).transpose();
  // Same objective (Ipopt's is the full cost: twice the QP's plus a constant; compare costs
  // of the two input sequences on the sparse problem).
  std::vector<CentroidalState> predicted;
  mpc.predict(u_mpc, predicted);
  for (int i = 0; i < c.horizon; ++i) {
    const VecX x_ipopt = z.segment(sparse.nu() + kStateSize * i, kStateSize);
    EXPECT_LT((predicted[static_cast<std::size_t>(i)] - x_ipopt).cwiseAbs().maxCoeff(),
              1e-6 * (1 + x_ipopt.cwiseAbs().maxCoeff()));
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, MpcVersusIpopt,
                         ::testing::Values(Case{"stance_h5", 5, false}, Case{"swing_h5", 5, true},
                                           Case{"stance_h10", 10, false}),
                         [](const auto& test_info) { return std::string(test_info.param.name); });

}  // namespace
}  // namespace mato::control
