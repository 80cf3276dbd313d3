#include "mato/control/condensing.hpp"

#include <cmath>

#include "mato/core/error.hpp"

namespace mato::control {

using namespace layout;

namespace {
constexpr int kNu = kInputSize;
constexpr int kNj = kNumJoints;
}  // namespace

CentroidalCondenser::CentroidalCondenser(int horizon)
    : horizon_(horizon), Sh_(static_cast<std::size_t>(horizon + 1), Mat6::Zero()),
      Sj_(static_cast<std::size_t>(horizon + 1), Mat6x12::Zero()),
      Bq_(MatX::Zero(6 * horizon, kNu * horizon)), weighted_(MatX::Zero(6, kNu * horizon)),
      base_residual_(VecX::Zero(6 * horizon)),
      free_(static_cast<std::size_t>(horizon + 1), CentroidalState::Zero()),
      weighted_error_(static_cast<std::size_t>(horizon), CentroidalState::Zero()) {
  ensure(horizon >= 1, "MPC horizon must be at least 1 step, got {}", horizon);
}

void CentroidalCondenser::condense(std::span<const StepLinearization> steps, double dt,
                                   const CentroidalState& x0,
                                   std::span<const CentroidalState> x_ref,
                                   std::span<const CentroidalInput> u_ref,
                                   const CentroidalState& state_weights,
                                   const CentroidalInput& input_weights, MatX& P, VecX& q) {
  const int n = horizon_;
  const auto N = static_cast<std::size_t>(n);
  ensure(steps.size() == N && x_ref.size() == N && u_ref.size() == N,
         "condense: {} steps, {} state and {} input references for a horizon of {}", steps.size(),
         x_ref.size(), u_ref.size(), n);
  ensure(P.rows() == kNu * n && P.cols() == kNu * n && q.size() == kNu * n,
         "condense: P is {} x {} and q has {} entries, expected {}", P.rows(), P.cols(), q.size(),
         kNu * n);
  const double dt2 = dt * dt;
  const double dt4 = dt2 * dt2;
  const auto Qh = state_weights.segment<6>(kMomentum);
  const auto Qb = state_weights.segment<6>(kBasePosition);
  const auto Qj = state_weights.segment<kNj>(kJointPosition);
  const auto Qv = state_weights.segment<kNj>(kJointVelocity);

  // Prefix sums of the transformed CMMs.
  for (std::size_t i = 0; i < N; ++i) {
    Sh_[i + 1] = Sh_[i] + steps[i].Ah;
    Sj_[i + 1] = Sj_[i] + steps[i].Aj;
  }

  // Base rows of G~^A: block (i - 1, s) is x[i]'s response to u_s, for s < i.
  Bq_.setZero();
  for (int s = 0; s < n; ++s) {
    const auto ss = static_cast<std::size_t>(s);
    const Mat6 Kh = Sh_[ss] + 0.5 * steps[ss].Ah;
    const Mat6x12 Kj = Sj_[ss] + 0.5 * steps[ss].Aj;
    for (int i = s + 1; i <= n; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      Bq_.block<6, kNj>(6 * (i - 1), kNu * s).noalias() = dt2 * (Sh_[ii] - Kh) * steps[ss].F;
      Bq_.block<6, kNj>(6 * (i - 1), kNu * s + kNj) = -dt2 * (Sj_[ii] - Kj);
    }
  }

  // Hessian, lower triangle first.
  P.setZero();
  const Vec6 sqrt_Qb = Qb.cwiseSqrt();
  for (int i = 1; i <= n; ++i) {
    const int cols = kNu * i;
    auto W = weighted_.leftCols(cols);
    W.noalias() = sqrt_Qb.asDiagonal() * Bq_.block(6 * (i - 1), 0, 6, cols);
    P.topLeftCorner(cols, cols).selfadjointView<Eigen::Lower>().rankUpdate(W.transpose());
  }
  for (int t = 0; t < n; ++t) {
    const auto tt = static_cast<std::size_t>(t);
    const Mat6x12 QF = Qh.asDiagonal() * steps[tt].F;
    for (int s = t; s < n; ++s) {
      const auto ss = static_cast<std::size_t>(s);
      // Momentum rows: x[i] for i > s sees dt F_s f_s and dt F_t f_t.
      P.block<kNj, kNj>(kNu * s, kNu * t).noalias() +=
          (dt2 * (n - s)) * steps[ss].F.transpose() * QF;
      // Joint rows: sum over i > s of dt^4 (i - s - 1/2)(i - t - 1/2) Q_j + dt^2 Q_v.
      double c = 0.0;
      for (int i = s + 1; i <= n; ++i) c += (i - s - 0.5) * (i - t - 0.5);
      P.block<kNj, kNj>(kNu * s + kNj, kNu * t + kNj).diagonal() +=
          (dt4 * c) * Qj + (dt2 * (n - s)) * Qv;
    }
    P.diagonal().segment<kNu>(kNu * t) += input_weights;
  }
  P.triangularView<Eigen::StrictlyUpper>() = P.transpose();

  // Free response and the weighted tracking errors.
  free_[0] = x0;
  const CentroidalInput zero = CentroidalInput::Zero();
  for (std::size_t i = 0; i < N; ++i) {
    discrete_step(steps[i], dt, free_[i], zero, free_[i + 1]);
    weighted_error_[i] = state_weights.cwiseProduct(free_[i + 1] - x_ref[i]);
    base_residual_.segment<6>(6 * static_cast<Eigen::Index>(i)) =
        weighted_error_[i].segment<6>(kBasePosition);
  }

  // Gradient q = G~^A' Q (x_free - x_ref) - R u_ref.
  q.noalias() = Bq_.transpose() * base_residual_;
  Vec6 momentum_sum = Vec6::Zero();  // sum over i > s of Q_h e_h[i]
  for (int s = n - 1; s >= 0; --s) {
    const auto ss = static_cast<std::size_t>(s);
    momentum_sum += weighted_error_[ss].segment<6>(kMomentum);
    q.segment<kNj>(kNu * s).noalias() += dt * steps[ss].F.transpose() * momentum_sum;
    auto qa = q.segment<kNj>(kNu * s + kNj);
    for (int i = s + 1; i <= n; ++i) {
      const CentroidalState& e = weighted_error_[static_cast<std::size_t>(i - 1)];
      qa += (dt2 * (i - s - 0.5)) * e.segment<kNj>(kJointPosition) +
            dt * e.segment<kNj>(kJointVelocity);
    }
    q.segment<kNu>(kNu * s) -= input_weights.cwiseProduct(u_ref[ss]);
  }
}

}  // namespace mato::control
