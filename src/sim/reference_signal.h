#pragma once

#include <vector>

#include "core/vehicle_model.h"
#include "scenario/scenario.h"

namespace tandem::sim {

// The input reference u_ref[k], k = 0..steps-1, that a profile gives
// (0 before its first step).
std::vector<double> ReferenceInputs(const ReferenceProfile& profile, int steps, double step_length_s);

// What the leader knows at step k of its reference at step k + l: the value
// of the newest reference step announced by k (docs/method.md 2.7: an unannounced
// step is unknown until it happens).
double KnownReferenceInput(const ReferenceProfile& profile, const std::vector<double>& inputs, int k, int l);

// A leader's reference over a run: its inputs u_ref[0..steps-1], the states
// x_ref[0..steps] they generate from its initial state (docs/method.md 2.7), and
// its profile (nullptr without one: the reference is 0).
struct LeaderReference {
  const ReferenceProfile* profile{nullptr};
  std::vector<double> inputs;
  std::vector<VehicleState> states;
};
LeaderReference ReferenceOf(const Scenario& scenario, const VehicleSpec& leader);

}  // namespace tandem::sim
