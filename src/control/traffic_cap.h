#pragma once

#include <optional>
#include <vector>

namespace tandem::control {

// Where a leader must be able to stop (docs/method.md 2.8, Tandem's
// extension): the rear of the vehicle ahead on its route, or the stop line
// of a red light (speed 0).
struct StopAhead {
  double distance_m{};  // from the leader's front bumper
  double speed_mps{};   // the obstacle's own speed
  bool vehicle{false};  // a vehicle (braked for at the leader's limit), not a stop line (braked for comfortably)
};

struct TrafficCapParams {
  double step_s{0.3};
  double comfortable_decel_mps2{2.0};  // the braking the leader plans for a stop line
  double obstacle_decel_mps2{4.0};     // a vehicle ahead may brake this hard (its limit)
  double standstill_gap_m{2.0};        // kept to the obstacle at rest
  double input_min_mps2{-4.0};         // the leader's own bound: a capped input never goes below it
};

// The leader's reference inputs over its horizon, from its speed now,
// lowered wherever following them would take it, braking at
// comfortable_decel_mps2, past the point where it must be at rest: the
// obstacle's own stopping point (a vehicle ahead braking at its limit), a
// standstill gap short. Nothing when the reference already keeps that
// distance, so that a road without traffic is left exactly as it was.
std::optional<std::vector<double>> CapReferenceInputs(double speed_mps, const std::vector<double>& reference_inputs,
                                                      const StopAhead& stop, const TrafficCapParams& params);

// A speed limit `limit_mps` from `distance_m` ahead on (0: the lane driven
// now): the reference inputs lowered where following them would reach the
// limit's start faster than braking at comfortable_decel_mps2 allows, or
// drive beyond it above the limit. Nothing where nothing is lowered.
std::optional<std::vector<double>> CapForSpeedLimit(double speed_mps, const std::vector<double>& reference_inputs,
                                                    double distance_m, double limit_mps,
                                                    const TrafficCapParams& params);

// Behind a vehicle ahead that keeps its speed: the reference inputs lowered
// to what the Intelligent Driver Model's interaction term allows,
// a_max (1 - (s* / s)^2) with s* = s0 + v T + v (v - v_o) / (2 sqrt(a_max b)),
// b the comfortable braking and T `time_gap_s`, over the horizon. Far
// behind it allows a_max, so the reference is left as it is; close, it
// brakes smoothly and settles at s* behind the vehicle's speed. Nothing
// where nothing is lowered.
std::optional<std::vector<double>> FollowVehicleInputs(double speed_mps, const std::vector<double>& reference_inputs,
                                                       const StopAhead& vehicle, const TrafficCapParams& params,
                                                       double max_accel_mps2, double time_gap_s);

}  // namespace tandem::control
