#pragma once
// Touchdown handling (Sec. V-B). The MPC cannot move contact times, so an early landing is met
// by moving the reference instead:
//  * each leg watches its knee: after its planned liftoff (and a blanking time for the takeoff
//    transients), an abrupt change of the knee velocity, relative to the plan's knee velocity,
//    over a short window means the foot hit the ground; so does the contact flag, where the
//    robot senses contact;
//  * a leg that lands before its planned touchdown has its reference shifted at once to the
//    touchdown point of the offline trajectory (its clock jumps ahead);
//  * once all four legs are down, the base and momentum reference is shifted to the point of
//    touchdown too (to the latest touchdown point among the legs that landed early), provided
//    the plan has all four legs in stance there (a jump's landing; a trot never has that).
// Late touchdowns are not handled (the plan's stance simply begins in the air).
#include <array>

#include "mato/control/plan.hpp"
#include "mato/control/reference_clock.hpp"

namespace mato::control {

struct TouchdownSettings {
  bool enabled = true;
  // Knee velocity change (rad/s) within `window` s, beyond the plan's own change, that counts
  // as an impact. Chosen: a landing on the Mini Cheetah's knee stops a swing of several rad/s
  // within a few milliseconds, while a tracked flight changes it far more slowly.
  double knee_velocity_jump = 3.0;
  double window = 0.006;
  double blanking = 0.05;  // s after liftoff during which nothing counts as a touchdown
  bool use_contact_sensing = true;
};

// One knee: the residual r = qd_knee - qd_knee_plan over a sliding window of time.
class KneeImpactDetector {
 public:
  static constexpr int kCapacity = 64;  // samples kept (window / control period must fit)

  explicit KneeImpactDetector(double window = 0.006, double threshold = 3.0)
      : window_(window), threshold_(threshold) {}
  void reset() { count_ = 0; }
  // Adds a sample; true when the residual changed by more than the threshold within the window.
  bool update(double t, double residual);

 private:
  double window_;
  double threshold_;
  std::array<double, kCapacity> time_{};
  std::array<double, kCapacity> value_{};
  int head_ = 0;   // index of the newest sample
  int count_ = 0;  // samples held
};

class TouchdownHandler {
 public:
  explicit TouchdownHandler(TouchdownSettings settings = {});

  // A new plan starts: every clock equals the nominal plan time again.
  void reset();
  // One control tick at nominal plan time t (time since the plan started) with the measured
  // joint velocities and contact flags. Returns the clocks to sample the plan with.
  const ReferenceClock& update(const Plan& plan, double t, const JointVector& joint_velocity,
                               const ContactSet& contact, bool contact_sensing);

  const ReferenceClock& clock() const { return clock_; }
  // Clock offsets (s) currently applied to the legs and the base.
  const std::array<double, kNumLegs>& leg_shift() const { return leg_shift_; }
  double base_shift() const { return base_shift_; }
  // Early touchdowns detected since reset().
  int early_touchdowns() const { return early_touchdowns_; }

 private:
  TouchdownSettings settings_;
  std::array<KneeImpactDetector, kNumLegs> detectors_;
  std::array<double, kNumLegs> leg_shift_{};
  double base_shift_ = 0.0;
  double pending_base_target_ = -1.0;  // latest touchdown point of early legs not yet applied
  int early_touchdowns_ = 0;
  ReferenceClock clock_;
  ReferencePoint sample_;
};

}  // namespace mato::control
