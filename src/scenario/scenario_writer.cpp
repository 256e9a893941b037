#include "scenario/scenario_writer.h"

#include <yaml-cpp/yaml.h>

#include "core/number_format.h"
#include "scenario/scenario_loader.h"

namespace tandem {
namespace {

// Numbers in the shortest text that reads back exactly.
YAML::Emitter& Put(YAML::Emitter& out, const char* key, double value) {
  return out << YAML::Key << key << YAML::Value << FormatDouble(value);
}
YAML::Emitter& Put(YAML::Emitter& out, const char* key, int value) {
  return out << YAML::Key << key << YAML::Value << value;
}
YAML::Emitter& Put(YAML::Emitter& out, const char* key, bool value) {
  return out << YAML::Key << key << YAML::Value << (value ? "true" : "false");
}
YAML::Emitter& Put(YAML::Emitter& out, const char* key, const std::string& value) {
  return out << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << value;
}

template <typename Items, typename Text>
void PutList(YAML::Emitter& out, const char* key, const Items& items, Text text) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& item : items) out << YAML::DoubleQuoted << text(item);
  out << YAML::EndSeq;
}

void PutSumo(YAML::Emitter& out, const SumoSetup& sumo) {
  auto same = [](const std::string& s) { return s; };
  auto path = [](const std::filesystem::path& p) { return p.string(); };
  out << YAML::Key << "sumo" << YAML::Value << YAML::BeginMap;
  Put(out, "network", sumo.network_file.string());
  PutList(out, "route", sumo.route_edges, same);
  Put(out, "loop", sumo.loop);
  if (!sumo.additional_files.empty()) PutList(out, "additional_files", sumo.additional_files, path);
  if (!sumo.route_files.empty()) PutList(out, "route_files", sumo.route_files, path);
  if (!sumo.extra_args.empty()) PutList(out, "extra_args", sumo.extra_args, same);
  // sumo.config is resolved into the keys above; a begin time other than 0 is kept.
  if (sumo.begin_s != 0.0) Put(out, "begin_s", sumo.begin_s);
  out << YAML::Key << "outputs" << YAML::Value << YAML::BeginMap;
  Put(out, "tripinfo", sumo.outputs.tripinfo);
  Put(out, "emission", sumo.outputs.emission);
  out << YAML::EndMap << YAML::EndMap;
}

std::string SafetyBrakeName(SafetyBrake brake) {
  switch (brake) {
    case SafetyBrake::kOff: return "off";
    case SafetyBrake::kEmergency: return "emergency";
    case SafetyBrake::kSound: return "sound";
  }
  return "off";
}

void PutControl(YAML::Emitter& out, const ControlConfig& c) {
  out << YAML::Key << "control" << YAML::Value << YAML::BeginMap;
  Put(out, "horizon_steps", c.horizon_steps);
  Put(out, "desired_gap_m", c.desired_gap_m);
  Put(out, "time_headway_s", c.time_headway_s);
  Put(out, "disturbance_feedback", c.disturbance_feedback);
  Put(out, "predecessor_state",
      std::string(c.predecessor_state == PredecessorState::kMeasured ? "measured" : "message"));
  Put(out, "beyond_horizon", std::string(c.beyond_horizon == BeyondHorizon::kHold ? "hold" : "zero"));
  Put(out, "safety_brake", SafetyBrakeName(c.safety_brake));
  Put(out, "leader_box_mps2", c.leader_box_mps2);
  out << YAML::Key << "codesign" << YAML::Value << YAML::BeginMap;
  const auto commitment = c.codesign.commitment;
  Put(out, "commitment",
      std::string(commitment == CodesignConfig::Commitment::kReliable ? "reliable"
                  : commitment == CodesignConfig::Commitment::kNone   ? "none"
                                                                      : "likely"));
  Put(out, "likely_quantile", c.codesign.likely_quantile);
  Put(out, "path_deadlines", c.codesign.path_deadlines);
  Put(out, "hold_beyond_horizon", c.codesign.hold_beyond_horizon);
  Put(out, "measure_predecessor", c.codesign.measure_predecessor);
  Put(out, "safety_brake", SafetyBrakeName(c.codesign.safety_brake));
  out << YAML::EndMap;
  out << YAML::Key << "input_bounds" << YAML::Value << YAML::BeginMap;
  Put(out, "min_mps2", c.input_bounds.min_mps2);
  Put(out, "max_mps2", c.input_bounds.max_mps2);
  out << YAML::EndMap << YAML::Key << "relative_state_bounds" << YAML::Value << YAML::BeginMap;
  Put(out, "position_m", c.relative_state_bounds.position_m);
  Put(out, "speed_mps", c.relative_state_bounds.speed_mps);
  out << YAML::EndMap << YAML::Key << "weights" << YAML::Value << YAML::BeginMap;
  Put(out, "position", c.weights.position);
  Put(out, "speed", c.weights.speed);
  Put(out, "input", c.weights.input);
  Put(out, "terminal_scale", c.weights.terminal_scale);
  out << YAML::EndMap << YAML::EndMap;
}

void PutPlatoons(YAML::Emitter& out, const std::vector<Platoon>& platoons) {
  out << YAML::Key << "platoons" << YAML::Value << YAML::BeginSeq;
  for (const Platoon& p : platoons) {
    out << YAML::BeginMap;
    Put(out, "id", p.id);
    Put(out, "lane", p.lane);
    if (!p.route_edges.empty()) PutList(out, "route", p.route_edges, [](const std::string& s) { return s; });
    out << YAML::Key << "vehicles" << YAML::Value << YAML::BeginSeq;
    for (const VehicleSpec& v : p.vehicles) {
      out << YAML::BeginMap;
      Put(out, "id", v.id);
      Put(out, "length_m", v.length_m);
      if (!v.vtype.empty()) Put(out, "vtype", v.vtype);
      Put(out, "position_m", v.initial_position_m);
      Put(out, "speed_mps", v.initial_speed_mps);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

void PutReferences(YAML::Emitter& out, const std::vector<ReferenceProfile>& references) {
  if (references.empty()) return;
  out << YAML::Key << "references" << YAML::Value << YAML::BeginSeq;
  for (const ReferenceProfile& r : references) {
    out << YAML::BeginMap;
    Put(out, "vehicle", r.vehicle);
    if (r.kind == ReferenceKind::kSteps) {
      Put(out, "kind", std::string("steps"));
      out << YAML::Key << "steps" << YAML::Value << YAML::BeginSeq;
      for (const ReferenceStep& s : r.steps) {
        out << YAML::Flow << YAML::BeginMap;
        Put(out, "step", s.step);
        Put(out, "accel_mps2", s.accel_mps2);
        Put(out, "announced_steps_ahead", s.announced_steps_ahead);
        out << YAML::EndMap;
      }
      out << YAML::EndSeq;
    } else {
      Put(out, "kind", std::string("sinusoid"));
      Put(out, "amplitude_mps", r.amplitude_mps);
      Put(out, "frequency_hz", r.frequency_hz);
      Put(out, "start_step", r.start_step);
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

void PutChannel(YAML::Emitter& out, const ChannelConfig& c) {
  out << YAML::Key << "channel" << YAML::Value << YAML::BeginMap;
  const bool ge = c.kind == ChannelKind::kGilbertElliott;
  Put(out, "model", std::string(ge ? "gilbert_elliott" : "iid"));
  Put(out, "p_success_good", c.p_success_good);
  if (ge) {
    Put(out, "p_success_bad", c.p_success_bad);
    Put(out, "p_good_to_bad", c.p_good_to_bad);
    Put(out, "p_bad_to_good", c.p_bad_to_good);
  }
  if (c.path_loss.enabled) {
    out << YAML::Key << "path_loss" << YAML::Value << YAML::BeginMap;
    Put(out, "midpoint_m", c.path_loss.midpoint_m);
    Put(out, "width_m", c.path_loss.width_m);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

void PutNetwork(YAML::Emitter& out, const NetworkConfig& n) {
  out << YAML::Key << "network" << YAML::Value << YAML::BeginMap;
  Put(out, "phi", n.phi);
  Put(out, "reliability_split", std::string(n.reliability_split == ReliabilitySplit::kPath ? "path" : "per_hop"));
  Put(out, "tau_bar_steps", n.tau_bar_steps);
  Put(out, "horizon_steps", n.horizon_steps);
  Put(out, "v2v_links", n.v2v_links);
  if (!n.base_stations.empty()) {
    out << YAML::Key << "base_stations" << YAML::Value << YAML::BeginSeq;
    for (const BaseStation& bs : n.base_stations) {
      out << YAML::Flow << YAML::BeginMap;
      Put(out, "id", bs.id);
      Put(out, "x_m", bs.x_m);
      Put(out, "y_m", bs.y_m);
      Put(out, "receiver_capacity", bs.receiver_capacity);
      Put(out, "transmitter_capacity", bs.transmitter_capacity);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  PutChannel(out, n.channel);
  if (n.cells) {
    out << YAML::Key << "cells" << YAML::Value << YAML::BeginMap;
    Put(out, "hysteresis_db", n.cells->hysteresis_db);
    Put(out, "time_to_trigger_steps", n.cells->time_to_trigger_steps);
    Put(out, "interruption_steps", n.cells->interruption_steps);
    Put(out, "range_m", CellRange(n));
    out << YAML::EndMap;
    out << YAML::Key << "backhaul" << YAML::Value << YAML::BeginMap;
    Put(out, "capacity", n.backhaul.capacity);
    Put(out, "latency_steps", n.backhaul.latency_steps);
    Put(out, "links", std::string(n.backhaul.all_pairs ? "all_pairs" : "neighbours"));
    out << YAML::EndMap;
  }
  if (!n.flows.empty()) {
    out << YAML::Key << "flows" << YAML::Value << YAML::BeginSeq;
    for (const FlowSpec& f : n.flows) {
      out << YAML::Flow << YAML::BeginMap;
      Put(out, "from", f.from);
      Put(out, "to", f.to);
      Put(out, "period_steps", f.period_steps);
      if (f.fixed_delay_steps) Put(out, "fixed_delay_steps", *f.fixed_delay_steps);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (!n.forced_delays.empty()) {
    out << YAML::Key << "forced_delays" << YAML::Value << YAML::BeginSeq;
    for (const ForcedDelay& f : n.forced_delays) {
      out << YAML::Flow << YAML::BeginMap;
      Put(out, "from", f.from);
      Put(out, "to", f.to);
      Put(out, "sent_step", f.sent_step);
      Put(out, "delay_steps", f.delay_steps);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
}

}  // namespace

std::string ResolvedScenarioYaml(const Scenario& s) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  Put(out, "name", s.name);
  Put(out, "description", s.description);
  out << YAML::Key << "seed" << YAML::Value << s.seed;
  Put(out, "steps", s.steps);
  Put(out, "step_length_s", s.step_length_s);
  PutSumo(out, s.sumo);
  PutControl(out, s.control);
  PutPlatoons(out, s.platoons);
  PutReferences(out, s.references);
  out << YAML::Key << "cacc" << YAML::Value << YAML::BeginMap;
  Put(out, "c1", s.cacc.c1);
  Put(out, "xi", s.cacc.xi);
  Put(out, "omega_n_radps", s.cacc.omega_n_radps);
  out << YAML::EndMap << YAML::Key << "ploeg" << YAML::Value << YAML::BeginMap;
  Put(out, "headway_s", s.ploeg.headway_s);
  Put(out, "kp", s.ploeg.kp);
  Put(out, "kd", s.ploeg.kd);
  Put(out, "standstill_m", s.ploeg.standstill_m);
  out << YAML::EndMap << YAML::Key << "vehicle" << YAML::Value << YAML::BeginMap;
  Put(out, "actuator_lag_s", s.vehicle.actuator_lag_s);
  out << YAML::EndMap;
  PutNetwork(out, s.network);
  out << YAML::EndMap;
  return "# The scenario as this run used it: defaults filled in, overrides applied (docs/outputs.md).\n" +
         std::string(out.c_str()) + "\n";
}

}  // namespace tandem
