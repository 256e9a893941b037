#include "sim/reference_signal.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tandem::sim {

std::vector<double> ReferenceInputs(const ReferenceProfile& profile, int steps, double step_length_s) {
  std::vector<double> inputs(static_cast<std::size_t>(steps), 0.0);
  if (profile.kind == ReferenceKind::kSteps) {
    for (const ReferenceStep& step : profile.steps) {
      for (int k = step.step; k < steps; ++k) inputs[static_cast<std::size_t>(k)] = step.accel_mps2;
    }
    return inputs;
  }
  // Speed deviation A sin(w t) has acceleration A w cos(w t); sampled at the
  // step's midpoint so that the discrete speed follows the sine closely.
  const double w = 2.0 * std::numbers::pi * profile.frequency_hz;
  for (int k = profile.start_step; k < steps; ++k) {
    const double t = (k - profile.start_step + 0.5) * step_length_s;
    inputs[static_cast<std::size_t>(k)] = profile.amplitude_mps * w * std::cos(w * t);
  }
  return inputs;
}

double KnownReferenceInput(const ReferenceProfile& profile, const std::vector<double>& inputs, int k, int l) {
  const int target = k + l;
  const int last = static_cast<int>(inputs.size()) - 1;
  if (profile.kind == ReferenceKind::kSinusoid) {
    return inputs[static_cast<std::size_t>(std::min(target, last))];
  }
  double known = 0.0;
  for (const ReferenceStep& step : profile.steps) {
    if (step.step > target) break;
    if (step.step - step.announced_steps_ahead <= k) known = step.accel_mps2;
  }
  return known;
}

LeaderReference ReferenceOf(const Scenario& scenario, const VehicleSpec& leader) {
  LeaderReference reference;
  reference.inputs.assign(static_cast<std::size_t>(scenario.steps), 0.0);
  for (const ReferenceProfile& profile : scenario.references) {
    if (profile.vehicle == leader.id) {
      reference.profile = &profile;
      reference.inputs = ReferenceInputs(profile, scenario.steps, scenario.step_length_s);
    }
  }
  const DoubleIntegrator model(scenario.step_length_s);
  VehicleState x{leader.initial_position_m, leader.initial_speed_mps};
  for (double u : reference.inputs) {
    reference.states.push_back(x);
    x = model.Step(x, u);
  }
  reference.states.push_back(x);
  return reference;
}

}  // namespace tandem::sim
