#include "control/traffic_cap.h"

#include <algorithm>
#include <cmath>

namespace tandem::control {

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
  std::vector<double> capped = reference_inputs;
  bool binding = false;
  double s = 0.0, v = std::max(0.0, speed_mps);
  for (double& u : capped) {
    // The largest speed v' after this step from which braking at b still
    // stops in the room left: v'^2 / 2b <= room - s - t (v + v') / 2.
    const double room_after = room_m - s - v * t / 2.0;
    const double v_allowed =
        room_after > 0.0 ? -b * t / 2.0 + std::sqrt(b * b * t * t / 4.0 + 2.0 * b * room_after) : 0.0;
    const double u_allowed = std::max({(v_allowed - v) / t, params.input_min_mps2, -v / t});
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

std::optional<std::vector<double>> CapForSpeedLimit(double speed_mps, const std::vector<double>& reference_inputs,
                                                    double distance_m, double limit_mps,
                                                    const TrafficCapParams& params) {
  const double t = params.step_s, b = params.comfortable_decel_mps2;
  std::vector<double> capped = reference_inputs;
  bool binding = false;
  double s = 0.0, v = std::max(0.0, speed_mps);
  for (double& u : capped) {
    // At the end of this step (its distance taken at the present speed),
    // at most the speed from which braking at b reaches the limit at its start.
    const double before_m = distance_m - s - v * t;
    const double v_allowed = before_m > 0.0 ? std::sqrt(limit_mps * limit_mps + 2.0 * b * before_m) : limit_mps;
    const double u_allowed = std::max({(v_allowed - v) / t, params.input_min_mps2, -v / t});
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
