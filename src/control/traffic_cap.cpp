#include "control/traffic_cap.h"

#include <algorithm>
#include <cmath>

namespace tandem::control {

namespace {

// The inputs followed step by step from `speed_mps`, each lowered (never
// below the input bound, never into reverse) where it would end the step
// faster than `allowed(s, v)` permits, s and v the distance driven and the
// speed at the step's start. Nothing where no input is lowered.
template <class AllowedSpeed>
std::optional<std::vector<double>> LowerInputs(double speed_mps, const std::vector<double>& inputs,
                                               const TrafficCapParams& params, AllowedSpeed allowed) {
  const double t = params.step_s;
  std::vector<double> capped = inputs;
  bool binding = false;
  double s = 0.0, v = std::max(0.0, speed_mps);
  for (double& u : capped) {
    const double u_allowed = std::max({(allowed(s, v) - v) / t, params.input_min_mps2, -v / t});
    if (u_allowed < u) {
      u = u_allowed;
      binding = true;
    }
    s += v * t + u * t * t / 2.0;
    v = std::max(0.0, v + u * t);
  }
  if (!binding) return std::nullopt;
  return capped;
}

}  // namespace

std::optional<std::vector<double>> CapReferenceInputs(double speed_mps, const std::vector<double>& reference_inputs,
                                                      const StopAhead& stop, const TrafficCapParams& params) {
  const double t = params.step_s;
  // A stop line is braked for comfortably; a vehicle ahead that brakes at
  // its limit is answered at the leader's own.
  const double b = stop.vehicle ? -params.input_min_mps2 : params.comfortable_decel_mps2;
  // Room to come to rest: up to the obstacle's own stopping point, less
  // what a last step that must end at rest drives beyond v^2 / 2b (at most
  // b t^2 / 8, when the speed is below b t).
  const double room_m = stop.distance_m + stop.speed_mps * stop.speed_mps / (2.0 * params.obstacle_decel_mps2) -
                        params.standstill_gap_m - b * t * t / 8.0;
  // The largest speed v' after a step from which braking at b still stops
  // in the room left: v'^2 / 2b <= room - s - t (v + v') / 2.
  return LowerInputs(speed_mps, reference_inputs, params, [&](double s, double v) {
    const double room_after = room_m - s - v * t / 2.0;
    return room_after > 0.0 ? -b * t / 2.0 + std::sqrt(b * b * t * t / 4.0 + 2.0 * b * room_after) : 0.0;
  });
}

std::optional<std::vector<double>> CapForSpeedLimit(double speed_mps, const std::vector<double>& reference_inputs,
                                                    double distance_m, double limit_mps,
                                                    const TrafficCapParams& params) {
  const double t = params.step_s, b = params.comfortable_decel_mps2;
  // At the end of a step (its distance taken at the present speed), at most
  // the speed from which braking at b reaches the limit at its start.
  return LowerInputs(speed_mps, reference_inputs, params, [&](double s, double v) {
    const double before_m = distance_m - s - v * t;
    return before_m > 0.0 ? std::sqrt(limit_mps * limit_mps + 2.0 * b * before_m) : limit_mps;
  });
}

std::optional<std::vector<double>> FollowVehicleInputs(double speed_mps, const std::vector<double>& reference_inputs,
                                                       const StopAhead& vehicle, const TrafficCapParams& params,
                                                       double max_accel_mps2, double time_gap_s) {
  const double t = params.step_s;
  const double a = max_accel_mps2, b = params.comfortable_decel_mps2;
  std::vector<double> capped = reference_inputs;
  bool binding = false;
  double gap = vehicle.distance_m, v = std::max(0.0, speed_mps);
  for (double& u : capped) {
    const double desired = params.standstill_gap_m +
                           std::max(0.0, v * time_gap_s + v * (v - vehicle.speed_mps) / (2.0 * std::sqrt(a * b)));
    const double ratio = desired / std::max(gap, 0.1);
    const double u_allowed = std::max({a * (1.0 - ratio * ratio), params.input_min_mps2, -v / t});
    if (u_allowed < u) {
      u = u_allowed;
      binding = true;
    }
    gap += (vehicle.speed_mps - v) * t - u * t * t / 2.0;
    v = std::max(0.0, v + u * t);
  }
  if (!binding) return std::nullopt;
  return capped;
}

}  // namespace tandem::control
