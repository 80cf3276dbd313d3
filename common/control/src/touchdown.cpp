#include "mato/control/touchdown.hpp"

#include <cmath>

namespace mato::control {

bool KneeImpactDetector::update(double t, double residual) {
  head_ = (head_ + 1) % kCapacity;
  time_[static_cast<std::size_t>(head_)] = t;
  value_[static_cast<std::size_t>(head_)] = residual;
  count_ = std::min(count_ + 1, kCapacity);
  // Compare the newest sample with every older one still inside the window.
  for (int k = 1; k < count_; ++k) {
    const auto i = static_cast<std::size_t>((head_ - k + kCapacity) % kCapacity);
    if (t - time_[i] > window_) break;
    if (std::abs(residual - value_[i]) > threshold_) return true;
  }
  return false;
}

TouchdownHandler::TouchdownHandler(TouchdownSettings settings) : settings_(settings) {
  for (auto& d : detectors_) d = KneeImpactDetector(settings_.window, settings_.knee_velocity_jump);
  reset();
}

void TouchdownHandler::reset() {
  for (auto& d : detectors_) d.reset();
  leg_shift_.fill(0.0);
  base_shift_ = 0.0;
  pending_base_target_ = -1.0;
  early_touchdowns_ = 0;
  clock_ = ReferenceClock::uniform(0.0);
}

const ReferenceClock& TouchdownHandler::update(const Plan& plan, double t, const JointVector& qd,
                                               const ContactSet& contact, bool contact_sensing) {
  if (!settings_.enabled) {
    clock_ = ReferenceClock::uniform(t);
    return clock_;
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<std::size_t>(leg);
    const double tl = t + leg_shift_[l];
    plan.sample(tl, sample_);
    const int knee = joint_index(leg, kKnee);
    const bool impact = detectors_[l].update(t, qd[knee] - sample_.knot.v[6 + knee]);
    const std::optional<Swing> swing = plan.swing_at(leg, tl);
    if (!swing || !std::isfinite(swing->touchdown)) continue;
    if (tl - swing->liftoff < settings_.blanking) continue;
    const bool sensed = settings_.use_contact_sensing && contact_sensing && contact[l];
    if (!(impact || sensed)) continue;
    // Early touchdown: jump this leg's reference to its planned touchdown point.
    leg_shift_[l] += swing->touchdown - tl;
    detectors_[l].reset();
    ++early_touchdowns_;
    pending_base_target_ = std::max(pending_base_target_, swing->touchdown);
  }

  bool all_down = true;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    all_down = all_down && plan.in_stance(leg, t + leg_shift_[static_cast<std::size_t>(leg)]);
  }
  if (all_down && pending_base_target_ >= 0.0) {
    const double tb = t + base_shift_;
    if (tb < pending_base_target_ && plan.all_in_stance(pending_base_target_)) {
      base_shift_ += pending_base_target_ - tb;
    }
    pending_base_target_ = -1.0;
  }

  clock_.base = t + base_shift_;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    clock_.legs[static_cast<std::size_t>(leg)] = t + leg_shift_[static_cast<std::size_t>(leg)];
  }
  return clock_;
}

}  // namespace mato::control
