#pragma once

#include <vector>

#include "core/vehicle_model.h"
#include "scenario/scenario.h"

namespace tandem::sim {

// u_ref[k] of a profile over a run of `steps` (0 before its first step; the
// last value holds beyond the run).
double ReferenceInputAt(const ReferenceProfile& profile, int k, int steps, double step_length_s);

// u_ref[0..steps-1], for plots and tests; the loop never builds it.
std::vector<double> ReferenceInputs(const ReferenceProfile& profile, int steps, double step_length_s);

// What the leader knows at step k of its reference at step k + l: the value
// of the newest reference step announced by k (docs/method.md 2.7: an
// unannounced step is unknown until it happens).
double KnownReferenceInput(const ReferenceProfile& profile, int k, int l, int steps, double step_length_s);

// A leader's reference over a run: its inputs u_ref[k] and the states
// x_ref[k] they generate from its initial state (docs/method.md 2.7),
// computed as the run asks for them, so that memory does not grow with the
// number of steps planned. Without a profile the reference is 0.
class LeaderReference {
 public:
  LeaderReference() = default;
  LeaderReference(const ReferenceProfile* profile, int steps, double step_length_s, VehicleState initial);

  const ReferenceProfile* profile() const { return profile_; }
  double InputAt(int k) const;
  double KnownInputAt(int k, int l) const;
  // Steps forward from the last state asked for; asking for an earlier step
  // starts again from the initial state.
  VehicleState StateAt(int k) const;

 private:
  const ReferenceProfile* profile_{nullptr};
  int steps_{0};
  double step_length_s_{0.3};
  VehicleState initial_;
  mutable int cached_step_{0};
  mutable VehicleState cached_state_;
};

LeaderReference ReferenceOf(const Scenario& scenario, const VehicleSpec& leader);

}  // namespace tandem::sim
