#include "scenario/control_section.h"

#include <string>

#include "scenario/scenario_loader.h"

namespace tandem::scenario_detail {
namespace {

SafetyBrake ReadSafetyBrake(MapReader& reader, const std::string& fallback) {
  const std::string brake = reader.Choice("safety_brake", {"off", "emergency", "sound"}, fallback);
  return brake == "emergency" ? SafetyBrake::kEmergency : brake == "sound" ? SafetyBrake::kSound : SafetyBrake::kOff;
}

CodesignConfig ReadCodesign(MapReader& reader) {
  CodesignConfig codesign;
  const std::string commitment = reader.Choice("commitment", {"likely", "reliable", "none"}, "none");
  codesign.commitment = commitment == "reliable" ? CodesignConfig::Commitment::kReliable
                        : commitment == "none"   ? CodesignConfig::Commitment::kNone
                                                 : CodesignConfig::Commitment::kLikely;
  codesign.likely_quantile = reader.Number("likely_quantile", codesign.likely_quantile);
  reader.Check(codesign.likely_quantile > 0.0 && codesign.likely_quantile < 1.0, "likely_quantile",
               "a probability strictly between 0 and 1");
  codesign.path_deadlines = reader.Boolean("path_deadlines", codesign.path_deadlines);
  codesign.hold_beyond_horizon = reader.Boolean("hold_beyond_horizon", codesign.hold_beyond_horizon);
  codesign.measure_predecessor = reader.Boolean("measure_predecessor", codesign.measure_predecessor);
  codesign.safety_brake = ReadSafetyBrake(reader, "sound");
  reader.Finish();
  return codesign;
}

}  // namespace

ControlConfig ReadControl(std::optional<MapReader> maybe_reader) {
  ControlConfig control;
  if (!maybe_reader) return control;
  MapReader& reader = *maybe_reader;
  control.horizon_steps = reader.Integer("horizon_steps", control.horizon_steps);
  // The QPs grow with H^2 per vehicle: 500 steps took 3.7 GB before it failed.
  reader.Check(control.horizon_steps >= 1 && control.horizon_steps <= kMostHorizonSteps, "horizon_steps",
               "a horizon of 1 to " + std::to_string(kMostHorizonSteps) + " steps");
  control.desired_gap_m = reader.Number("desired_gap_m", control.desired_gap_m);
  reader.Check(control.desired_gap_m >= 0.0, "desired_gap_m", "a gap >= 0");
  control.time_headway_s = reader.Number("time_headway_s", control.time_headway_s);
  reader.Check(control.time_headway_s >= 0.0, "time_headway_s", "a time headway >= 0 s");
  control.disturbance_feedback = reader.Boolean("disturbance_feedback", control.disturbance_feedback);
  control.predecessor_state = reader.Choice("predecessor_state", {"message", "measured"}, "message") == "measured"
                                  ? PredecessorState::kMeasured
                                  : PredecessorState::kMessage;
  control.beyond_horizon =
      reader.Choice("beyond_horizon", {"zero", "hold"}, "zero") == "hold" ? BeyondHorizon::kHold : BeyondHorizon::kZero;
  control.safety_brake = ReadSafetyBrake(reader, "off");
  if (auto codesign = reader.Child("codesign")) control.codesign = ReadCodesign(*codesign);
  control.leader_box_mps2 = reader.Number("leader_box_mps2", control.leader_box_mps2);
  reader.Check(control.leader_box_mps2 >= 0.0, "leader_box_mps2", "a half-width >= 0");
  if (auto bounds = reader.Child("input_bounds")) {
    control.input_bounds.min_mps2 = bounds->Number("min_mps2", control.input_bounds.min_mps2);
    control.input_bounds.max_mps2 = bounds->Number("max_mps2", control.input_bounds.max_mps2);
    bounds->Check(control.input_bounds.min_mps2 < 0.0, "min_mps2", "a deceleration bound < 0");
    bounds->Check(control.input_bounds.max_mps2 > 0.0, "max_mps2", "an acceleration bound > 0");
    bounds->Finish();
  }
  if (auto box = reader.Child("relative_state_bounds")) {
    auto& bounds = control.relative_state_bounds;
    bounds.position_m = box->Number("position_m", bounds.position_m);
    box->Check(bounds.position_m > 0.0, "position_m", "a half-width > 0");
    bounds.speed_mps = box->Number("speed_mps", bounds.speed_mps);
    box->Check(bounds.speed_mps > 0.0, "speed_mps", "a half-width > 0");
    box->Finish();
  }
  if (auto weights = reader.Child("weights")) {
    auto& w = control.weights;
    for (auto [key, field] : {std::pair{"position", &w.position}, std::pair{"speed", &w.speed},
                              std::pair{"input", &w.input}, std::pair{"terminal_scale", &w.terminal_scale}}) {
      *field = weights->Number(key, *field);
      weights->Check(*field >= 0.0, key, "a weight >= 0");
    }
    weights->Finish();
  }
  reader.Finish();
  return control;
}

CaccConfig ReadCacc(std::optional<MapReader> maybe_reader) {
  CaccConfig cacc;
  if (!maybe_reader) return cacc;
  MapReader& reader = *maybe_reader;
  cacc.c1 = reader.Number("c1", cacc.c1);
  reader.Check(cacc.c1 >= 0.0 && cacc.c1 <= 1.0, "c1", "a weight from 0 to 1");
  cacc.xi = reader.Number("xi", cacc.xi);
  reader.Check(cacc.xi >= 1.0, "xi", "a damping ratio >= 1");
  cacc.omega_n_radps = reader.Number("omega_n_radps", cacc.omega_n_radps);
  reader.Check(cacc.omega_n_radps > 0.0, "omega_n_radps", "a bandwidth > 0");
  reader.Finish();
  return cacc;
}

PloegConfig ReadPloeg(std::optional<MapReader> maybe_reader) {
  PloegConfig ploeg;
  if (!maybe_reader) return ploeg;
  MapReader& reader = *maybe_reader;
  ploeg.headway_s = reader.Number("headway_s", ploeg.headway_s);
  reader.Check(ploeg.headway_s > 0.0, "headway_s", "a time headway > 0 s");
  ploeg.kp = reader.Number("kp", ploeg.kp);
  reader.Check(ploeg.kp >= 0.0, "kp", "a gain >= 0");
  ploeg.kd = reader.Number("kd", ploeg.kd);
  reader.Check(ploeg.kd >= 0.0, "kd", "a gain >= 0");
  ploeg.standstill_m = reader.Number("standstill_m", ploeg.standstill_m);
  reader.Check(ploeg.standstill_m >= 0.0, "standstill_m", "a distance >= 0");
  reader.Finish();
  return ploeg;
}

VehicleDynamics ReadVehicle(std::optional<MapReader> maybe_reader) {
  VehicleDynamics vehicle;
  if (!maybe_reader) return vehicle;
  MapReader& reader = *maybe_reader;
  vehicle.actuator_lag_s = reader.Number("actuator_lag_s", vehicle.actuator_lag_s);
  reader.Check(vehicle.actuator_lag_s >= 0.0 && vehicle.actuator_lag_s <= 10.0, "actuator_lag_s",
               "a time constant from 0 to 10 s");
  reader.Finish();
  return vehicle;
}

}  // namespace tandem::scenario_detail
