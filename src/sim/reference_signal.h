#pragma once

#include <vector>

#include "scenario/scenario.h"

namespace tandem::sim {

// The input reference u_ref[k], k = 0..steps-1, that a profile gives
// (0 before its first step).
std::vector<double> ReferenceInputs(const ReferenceProfile& profile, int steps, double step_length_s);

// What the leader knows at step k of its reference at step k + l: the value
// of the newest reference step announced by k (method.md 2.7: an unannounced
// step is unknown until it happens).
double KnownReferenceInput(const ReferenceProfile& profile, const std::vector<double>& inputs, int k, int l);

}  // namespace tandem::sim
