#include "sim/record/run_summary.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "control/method.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/stats.h"
#include "sim/record/step_files.h"

namespace tandem::sim {
namespace {

using Json = nlohmann::ordered_json;

// NaN has no JSON form: write null, which pandas and json readers take as missing.
Json Number(double value) { return std::isfinite(value) ? Json(value) : Json(); }
Json Text(const std::string& value) { return value.empty() ? Json() : Json(value); }

// By the status's name; the enum's order is the names' alphabetical one.
Json FallbacksJson(const std::map<control::QpStatus, int>& by_reason) {
  Json json = Json::object();
  for (const auto& [status, count] : by_reason) json[control::QpStatusName(status)] = count;
  return json;
}

Json VehiclesJson(const std::vector<VehicleMetrics>& vehicles) {
  Json list = Json::array();
  for (const VehicleMetrics& v : vehicles) {
    list.push_back({{"id", v.id},
                    {"role", v.is_leader ? "leader" : "follower"},
                    {"cost", Number(v.cost)},
                    {"cost_scenario_gap", Number(v.cost_scenario_gap)},
                    {"state_cost", Number(v.state_cost)},
                    {"input_cost", Number(v.input_cost)},
                    {"rms_spacing_error_m", Number(v.rms_spacing_error_m)},
                    {"max_abs_spacing_error_m", Number(v.max_abs_spacing_error_m)},
                    {"min_gap_m", Number(v.min_gap_m)},
                    {"rms_accel_mps2", Number(v.rms_accel_mps2)},
                    {"rms_jerk_mps3", Number(v.rms_jerk_mps3)},
                    {"spacing_error_amplification", Number(v.spacing_error_amplification)}});
  }
  return list;
}

// [{id, cost, state_cost, input_cost}] in platoon order, as comparison.json lists them.
Json CostsJson(const std::vector<VehicleMetrics>& vehicles) {
  Json list = Json::array();
  for (const VehicleMetrics& v : vehicles) {
    list.push_back({{"id", v.id},
                    {"cost", v.cost},
                    {"state_cost", v.state_cost},
                    {"input_cost", v.input_cost},
                    {"cost_scenario_gap", v.cost_scenario_gap}});
  }
  return list;
}

Json Stats(const TimingSketch& samples) {
  if (samples.empty()) return Json();
  return Json{{"median", samples.Quantile(0.5)}, {"p95", samples.Quantile(0.95)}, {"max", samples.Max()}};
}

Json CollisionsJson(const std::vector<CollisionEvent>& collisions) {
  Json events = Json::array();
  for (const CollisionEvent& c : collisions) {
    events.push_back({{"step", c.step}, {"collider", c.collider}, {"victim", c.victim}, {"lane", c.lane_id}});
  }
  return events;
}

}  // namespace

namespace {

double Sum(const std::vector<VehicleMetrics>& vehicles, double VehicleMetrics::*field) {
  double total = 0.0;
  for (const VehicleMetrics& v : vehicles) total += v.*field;
  return total;
}

}  // namespace

double RunSummary::total_cost() const { return Sum(vehicles, &VehicleMetrics::cost); }
double RunSummary::total_state_cost() const { return Sum(vehicles, &VehicleMetrics::state_cost); }
double RunSummary::total_cost_scenario_gap() const { return Sum(vehicles, &VehicleMetrics::cost_scenario_gap); }

void WriteJsonFile(const std::filesystem::path& path, const Json& json) {
  WriteFileAtomically(path, json.dump(2) + "\n");
}

void WriteSummaryJson(const std::filesystem::path& path, const RunSummary& s) {
  Json stations = Json::array();
  for (const BaseStation& bs : s.base_stations) stations.push_back({{"id", bs.id}, {"x_m", bs.x_m}, {"y_m", bs.y_m}});
  Json summary = {
      {"schema_version", kStepsSchemaVersion},
      {"scenario", s.scenario},
      {"scenario_file", s.scenario_file.filename().string()},
      {"method", s.method},
      {"plant", s.plant},
      {"seed", s.seed},
      {"steps", s.steps_done},
      {"steps_planned", s.steps_planned},
      {"step_length_s", s.step_length_s},
      {"completed", s.completed},
      {"failure", s.failure},
      {"sumo", {{"backend", Text(s.sumo_backend)}, {"version", Text(s.sumo_version)}}},
      {"vehicles", VehiclesJson(s.vehicles)},
      {"base_stations", stations},
      {"total_cost", Number(s.total_cost())},
      {"total_cost_scenario_gap", Number(s.total_cost_scenario_gap())},
      {"total_state_cost", Number(s.total_state_cost())},
      {"collisions", s.collisions.size()},
      {"collision_events", CollisionsJson(s.collisions)},
      {"speed_clamps", s.health.speed_clamps},
      {"fallbacks", s.fallbacks},
      {"fallbacks_by_reason", FallbacksJson(s.fallbacks_by_reason)},
      {"bound_violations", s.bound_violations},
      {"max_violation", s.max_violation},
      {"prediction_failures", s.prediction_failures},
      {"safety_brakes", s.safety_brakes},
      {"tau_bar_exceeded", s.tau_bar_exceeded},
      {"wall_s", s.wall_s},
      {"real_time_factor", Number(s.real_time_factor)},
      {"health", HealthJson(s.health)},
  };
  // The same keys with and without a network: null where none ran.
  for (const char* part : {"packets", "schedule", "solve_ms"}) {
    summary[std::string("network_") + part] = s.network ? s.network->at(part) : Json();
  }
  // A corridor's serving cells (docs/method.md 1.7); absent for one cell,
  // whose summary stays as it was.
  if (s.network && s.network->contains("cells")) summary["network_cells"] = s.network->at("cells");
  summary["timing"] = {{"dmpc_ms", Stats(s.dmpc_ms)},
                       {"leader_dmpc_ms", Stats(s.leader_dmpc_ms)},
                       {"rpnc_ms", Stats(s.rpnc_ms)},
                       {"phases_ms",
                        {{"observe", s.phases.observe_ms},
                         {"plan", s.phases.plan_ms},
                         {"decide", s.phases.decide_ms},
                         {"send", s.phases.send_ms},
                         {"record", s.phases.record_ms},
                         {"advance", s.phases.advance_ms}}},
                       {"wall_s", s.wall_s},
                       {"real_time_factor", Number(s.real_time_factor)}};
  WriteJsonFile(path, summary);
}

Json ComparisonEntryJson(const RunSummary& r) {
  const auto method = control::ParseMethod(r.method);
  return {{"information", method ? control::MethodInformation(*method) : ""},
          {"total_cost", r.total_cost()},
          {"total_cost_scenario_gap", r.total_cost_scenario_gap()},
          {"vehicles", CostsJson(r.vehicles)},
          {"collisions", r.collisions.size()},
          {"bound_violations", r.bound_violations},
          {"max_violation", r.max_violation},
          {"fallbacks", r.fallbacks},
          {"fallbacks_by_reason", FallbacksJson(r.fallbacks_by_reason)},
          {"prediction_failures", r.prediction_failures},
          {"safety_brakes", r.safety_brakes},
          {"tau_bar_exceeded", r.tau_bar_exceeded},
          {"total_state_cost", r.total_state_cost()},
          {"timing", {{"dmpc_ms", Stats(r.dmpc_ms)}, {"leader_dmpc_ms", Stats(r.leader_dmpc_ms)}}}};
}

}  // namespace tandem::sim
