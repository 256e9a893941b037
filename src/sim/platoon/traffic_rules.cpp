#include "sim/platoon/traffic_rules.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tandem::sim {
namespace {

// Back at its reference's speed within this, a leader stops catching up.
constexpr double kCaughtUpMps = 0.1;
// Behind a vehicle that is not in its platoon, a leader keeps this time gap
// beyond the platoon's own standstill gap.
constexpr double kTimeGapS = 1.0;
// Behind a vehicle that cut in, a follower settles at this standstill gap
// and time gap: the room it has is short.
constexpr double kCutInGapM = 2.0;
constexpr double kCutInTimeGapS = 0.5;
// Closer than this to where it would stop at a stop line, a leader stays
// where it is: SUMO holds a vehicle at a red light's line anyway.
constexpr double kCreepM = 0.25;
// A leader catching up closes the room to what is ahead in about this time.
constexpr double kClosingTimeS = 2.0;
// A follower rejoining its predecessor drives at most this much faster.
constexpr double kRejoinClosingMps = 3.0;

}  // namespace

TrafficRules::TrafficRules(const Scenario& scenario, const std::vector<Member>& members)
    : members_(members),
      vehicle_gap_m_(scenario.control.desired_gap_m),
      offset_m_(members.size(), 0.0),
      catching_up_(members.size(), 0),
      radar_(members.size(), 0),
      bounds_(scenario.control.relative_state_bounds) {
  params_.step_s = scenario.step_length_s;
  params_.comfortable_decel_mps2 = kComfortableDecelMps2;
  params_.obstacle_decel_mps2 = -scenario.control.input_bounds.min_mps2;
  params_.input_min_mps2 = scenario.control.input_bounds.min_mps2;
  max_accel_mps2_ = scenario.control.input_bounds.max_mps2;
}

LeaderTarget TrafficRules::At(int k, std::size_t i, const VehicleObservation& observed,
                              std::vector<double> reference_inputs) {
  const VehicleState reference = members_[i].reference.StateAt(k);
  LeaderTarget target{reference.position_m - offset_m_[i], reference.speed_mps, std::move(reference_inputs), false};
  std::optional<std::vector<double>> capped;
  double speed_cap_mps = std::numeric_limits<double>::infinity();
  for (const SeenAhead& stop : observed.ahead) {
    if (stop.kind == SeenAhead::Kind::kSpeedLimit) {
      if (auto lower = control::CapForSpeedLimit(observed.speed_mps, capped ? *capped : target.inputs, stop.distance_m,
                                                 stop.speed_mps, params_)) {
        capped = std::move(lower);
      }
      if (stop.distance_m <= 0.0) speed_cap_mps = std::min(speed_cap_mps, stop.speed_mps);
      // A limit the horizon can reach binds the whole plan: the inputs the
      // leader promises now must not carry it into a slower lane too fast.
      const double horizon_s = params_.step_s * static_cast<double>(target.inputs.size());
      const double reach_m = observed.speed_mps * horizon_s + max_accel_mps2_ * horizon_s * horizon_s / 2.0;
      if (stop.distance_m <= reach_m) target.max_speed_mps = std::min(target.max_speed_mps, stop.speed_mps);
      continue;
    }
    const bool vehicle = stop.kind == SeenAhead::Kind::kVehicle;
    // A yellow light, and a junction to give way at, are stopped for where
    // comfortable braking can; closer, the leader drives on, committed (as
    // SUMO's drivers do).
    const bool committable = stop.kind == SeenAhead::Kind::kYellowLight || stop.kind == SeenAhead::Kind::kGiveWay;
    if (committable && !CanStopComfortably(observed.speed_mps, stop.distance_m)) continue;
    control::TrafficCapParams params = params_;
    params.standstill_gap_m = vehicle ? vehicle_gap_m_ : kStopLineGapM;
    // What a leader catching up aims at, rather than its reference's speed:
    // behind a vehicle, the speed at which the driver model's desired gap
    // s0 + v T is the gap it has; before a stop line, what closes the slack
    // between the room left and its comfortable stopping distance in
    // kClosingTimeS. So it settles behind a slower vehicle, and creeps to
    // the line, instead of braking and starting again.
    if (vehicle) {
      speed_cap_mps = std::min(speed_cap_mps, std::max(0.0, stop.distance_m - params.standstill_gap_m) / kTimeGapS);
    } else {
      const double slack_m = stop.distance_m - params.standstill_gap_m -
                             observed.speed_mps * observed.speed_mps / (2.0 * kComfortableDecelMps2);
      speed_cap_mps = std::min(speed_cap_mps, slack_m > kCreepM ? slack_m / kClosingTimeS : 0.0);
    }
    // Each stop lowers what the one before left: behind a vehicle, first
    // the driver model's comfortable following, then the hard condition
    // that it can stop if the vehicle brakes at its limit.
    const control::StopAhead ahead{stop.distance_m, stop.speed_mps, vehicle};
    if (vehicle) {
      if (auto lower = control::FollowVehicleInputs(observed.speed_mps, capped ? *capped : target.inputs, ahead, params,
                                                    max_accel_mps2_, kTimeGapS)) {
        capped = std::move(lower);
      }
    }
    if (auto lower = control::CapReferenceInputs(observed.speed_mps, capped ? *capped : target.inputs, ahead, params)) {
      capped = std::move(lower);
    }
  }
  target.moved = offset_m_[i] != 0.0;
  if (!capped && !catching_up_[i]) return target;
  // Anchored on the leader: no position error to make up for.
  offset_m_[i] = reference.position_m - observed.position_m;
  target.position_m = observed.position_m;
  target.anchored = true;
  target.moved = true;
  if (capped) {
    target.speed_mps = observed.speed_mps;
    target.inputs = *capped;
    target.capped = true;
  } else {
    // Held back all the same (at rest before a red light, behind a standing vehicle).
    target.capped = speed_cap_mps < target.speed_mps;
    target.speed_mps = std::min(target.speed_mps, speed_cap_mps);
  }
  catching_up_[i] = observed.speed_mps < reference.speed_mps - kCaughtUpMps;
  return target;
}

std::optional<std::vector<double>> TrafficRules::RadarInputs(std::size_t i,
                                                             const std::vector<VehicleObservation>& observed,
                                                             const std::vector<double>& planned_inputs) {
  const Member& m = members_[i];
  const VehicleObservation& own = observed[i];
  const std::size_t pred = *m.predecessor;
  const double gap_m = observed[pred].position_m - members_[pred].spec->length_m - own.position_m;
  // What lies between it and its predecessor: a vehicle that cut in, or a
  // light or a junction to give way at that the predecessor drove over,
  // stopped for only where comfortable braking can (closer, it is
  // committed and follows its predecessor over the line, as SUMO's drivers
  // do at yellow).
  const SeenAhead* between = own.ahead.empty() ? nullptr : &own.ahead.front();
  if (between && between->kind != SeenAhead::Kind::kVehicle &&
      !CanStopComfortably(own.speed_mps, between->distance_m)) {
    between = nullptr;
  }
  const bool cut_in = between != nullptr;
  const bool settled = std::abs(gap_m - vehicle_gap_m_) <= bounds_.position_m / 2.0 &&
                       std::abs(observed[pred].speed_mps - own.speed_mps) <= bounds_.speed_mps / 2.0;
  radar_[i] = cut_in || radar_[pred] || (radar_[i] && !settled);
  if (!radar_[i] || planned_inputs.empty()) return std::nullopt;
  control::TrafficCapParams params = params_;
  std::optional<std::vector<double>> capped;
  if (cut_in && between->kind == SeenAhead::Kind::kVehicle) {
    params.standstill_gap_m = kCutInGapM;
    const control::StopAhead ahead{between->distance_m, between->speed_mps, true};
    capped =
        control::FollowVehicleInputs(own.speed_mps, planned_inputs, ahead, params, max_accel_mps2_, kCutInTimeGapS);
    if (auto lower = control::CapReferenceInputs(own.speed_mps, capped ? *capped : planned_inputs, ahead, params)) {
      capped = std::move(lower);
    }
    return capped;
  }
  params.standstill_gap_m = vehicle_gap_m_;
  capped = control::FollowVehicleInputs(own.speed_mps, planned_inputs, {gap_m, observed[pred].speed_mps, true}, params,
                                        max_accel_mps2_, 0.0);
  if (cut_in) {
    // A light or a junction its predecessor drove over: it stops at the line.
    params.standstill_gap_m = kStopLineGapM;
    if (auto lower = control::CapReferenceInputs(own.speed_mps, capped ? *capped : planned_inputs,
                                                 {between->distance_m, 0.0, false}, params)) {
      capped = std::move(lower);
    }
  }
  // Rejoining, it closes the gap at most kRejoinClosingMps faster than its
  // predecessor drives: a platoon split at a light catches up at the road's
  // pace, not at its input bound. Behind a predecessor that is rejoining
  // too, it keeps that one's speed: the tail closes as a block, each member
  // no faster than the first.
  const double closing_mps =
      radar_[pred] ? 0.0 : std::clamp((gap_m - vehicle_gap_m_) / kClosingTimeS, 0.0, kRejoinClosingMps);
  if (auto lower = control::CapForSpeedLimit(own.speed_mps, capped ? *capped : planned_inputs, 0.0,
                                             observed[pred].speed_mps + closing_mps, params)) {
    capped = std::move(lower);
  }
  // At rest behind a stop, the DMPC's plan (its predecessor long gone) may
  // brake on: the radar drives it as the vehicle can, never below rest.
  std::vector<double> driven = capped ? *capped : planned_inputs;
  double v = std::max(0.0, own.speed_mps);
  bool raised = false;
  for (double& u : driven) {
    if (u < -v / params.step_s) {
      u = -v / params.step_s;
      raised = true;
    }
    v = std::max(0.0, v + u * params.step_s);
  }
  if (raised) capped = std::move(driven);
  return capped;
}

}  // namespace tandem::sim
