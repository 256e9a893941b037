#include "sim/parts/reference_signal.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tandem::sim {

double ReferenceInputAt(const ReferenceProfile& profile, int k, int steps, double step_length_s) {
  k = std::min(k, steps - 1);
  if (profile.kind == ReferenceKind::kSteps) {
    double u = 0.0;
    for (const ReferenceStep& step : profile.steps) {
      if (step.step <= k) u = step.accel_mps2;
    }
    return u;
  }
  if (k < profile.start_step) return 0.0;
  // Speed deviation A sin(w t) has acceleration A w cos(w t); sampled at the
  // step's midpoint so that the discrete speed follows the sine closely.
  const double w = 2.0 * std::numbers::pi * profile.frequency_hz;
  const double t = (k - profile.start_step + 0.5) * step_length_s;
  return profile.amplitude_mps * w * std::cos(w * t);
}

std::vector<double> ReferenceInputs(const ReferenceProfile& profile, int steps, double step_length_s) {
  std::vector<double> inputs;
  for (int k = 0; k < steps; ++k) inputs.push_back(ReferenceInputAt(profile, k, steps, step_length_s));
  return inputs;
}

double KnownReferenceInput(const ReferenceProfile& profile, int k, int l, int steps, double step_length_s) {
  const int target = k + l;
  if (profile.kind == ReferenceKind::kSinusoid) return ReferenceInputAt(profile, target, steps, step_length_s);
  double known = 0.0;
  for (const ReferenceStep& step : profile.steps) {
    if (step.step > target) break;
    if (step.step - step.announced_steps_ahead <= k) known = step.accel_mps2;
  }
  return known;
}

LeaderReference::LeaderReference(const ReferenceProfile* profile, int steps, double step_length_s, VehicleState initial)
    : profile_(profile), steps_(steps), step_length_s_(step_length_s), initial_(initial), cached_state_(initial) {}

double LeaderReference::InputAt(int k) const {
  return profile_ ? ReferenceInputAt(*profile_, k, steps_, step_length_s_) : 0.0;
}

double LeaderReference::KnownInputAt(int k, int l) const {
  return profile_ ? KnownReferenceInput(*profile_, k, l, steps_, step_length_s_) : 0.0;
}

VehicleState LeaderReference::StateAt(int k) const {
  if (k < cached_step_) {
    cached_step_ = 0;
    cached_state_ = initial_;
  }
  const DoubleIntegrator model(step_length_s_);
  for (; cached_step_ < k; ++cached_step_) cached_state_ = model.Step(cached_state_, InputAt(cached_step_));
  return cached_state_;
}

LeaderReference ReferenceOf(const Scenario& scenario, const VehicleSpec& leader) {
  const ReferenceProfile* found = nullptr;
  for (const ReferenceProfile& profile : scenario.references) {
    if (profile.vehicle == leader.id) found = &profile;
  }
  return LeaderReference(found, scenario.steps, scenario.step_length_s,
                         {leader.initial_position_m, leader.initial_speed_mps});
}

}  // namespace tandem::sim
