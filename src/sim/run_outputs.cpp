#include "sim/run_outputs.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/stats.h"

namespace tandem::sim {
namespace {

CsvWriter::Row& AddOptional(CsvWriter::Row& row, double value) {
  return std::isnan(value) ? row.AddEmpty() : row.Add(value);
}

// NaN has no JSON form: write null, which pandas and json readers take as missing.
nlohmann::ordered_json Number(double value) { return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(); }

}  // namespace

StepsCsv::StepsCsv(const std::filesystem::path& path)
    : writer_(path, {"k", "time_s", "sumo_time_s", "vehicle", "platoon", "method", "position_m", "speed_mps",
                     "accel_mps2", "gap_m", "tracking_error", "reference_accel_mps2", "x_m", "y_m", "angle_deg",
                     "lane", "lane_position_m", "info_age_used", "predicted_age_head", "tau_out_steps",
                     "promise_half_width_mps2", "stage1_status", "stage2_status", "prediction_failed"}) {}

void StepsCsv::Write(const StepRecord& r) {
  CsvWriter::Row row;
  row.Add(r.k).Add(r.time_s).Add(r.sumo_time_s).Add(r.vehicle).Add(r.platoon).Add(r.method);
  row.Add(r.position_m).Add(r.speed_mps).Add(r.accel_mps2);
  AddOptional(row, r.gap_m);
  row.Add(r.tracking_error);
  AddOptional(row, r.reference_accel_mps2);
  row.Add(r.x_m).Add(r.y_m).Add(r.angle_deg).Add(r.lane).Add(r.lane_position_m);
  for (const auto& value : {r.info_age_used, r.predicted_age_head, r.tau_out_steps}) {
    value ? row.Add(*value) : row.AddEmpty();
  }
  AddOptional(row, r.promise_half_width_mps2);
  r.stage1_status.empty() ? row.AddEmpty() : row.Add(r.stage1_status);
  r.stage2_status.empty() ? row.AddEmpty() : row.Add(r.stage2_status);
  r.prediction_failed ? row.Add(*r.prediction_failed) : row.AddEmpty();
  writer_.Write(row);
}

TimingCsv::TimingCsv(const std::filesystem::path& path)
    : writer_(path, {"k", "vehicle", "stage1_ms", "stage2_ms", "rpnc_ms"}) {}

void TimingCsv::Write(int k, const std::string& vehicle, double stage1_ms, double stage2_ms, double rpnc_ms) {
  CsvWriter::Row row;
  row.Add(k).Add(vehicle).Add(stage1_ms).Add(stage2_ms).Add(rpnc_ms);
  writer_.Write(row);
}

nlohmann::ordered_json CostsJson(const std::vector<VehicleMetrics>& vehicles) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const VehicleMetrics& v : vehicles) {
    list.push_back({{"id", v.id}, {"cost", v.cost}, {"state_cost", v.state_cost}, {"input_cost", v.input_cost}});
  }
  return list;
}

void WriteSummaryJson(const std::filesystem::path& path, const RunSummary& s) {
  nlohmann::ordered_json vehicles = nlohmann::ordered_json::array();
  for (const VehicleMetrics& v : s.vehicles) {
    vehicles.push_back({{"id", v.id},
                        {"role", v.is_leader ? "leader" : "follower"},
                        {"cost", Number(v.cost)},
                        {"state_cost", Number(v.state_cost)},
                        {"input_cost", Number(v.input_cost)},
                        {"rms_spacing_error_m", Number(v.rms_spacing_error_m)},
                        {"max_abs_spacing_error_m", Number(v.max_abs_spacing_error_m)},
                        {"min_gap_m", Number(v.min_gap_m)},
                        {"rms_accel_mps2", Number(v.rms_accel_mps2)},
                        {"rms_jerk_mps3", Number(v.rms_jerk_mps3)},
                        {"spacing_error_amplification", Number(v.spacing_error_amplification)}});
  }
  double total_cost = 0.0;
  for (const VehicleMetrics& v : s.vehicles) total_cost += v.cost;
  nlohmann::ordered_json collision_events = nlohmann::ordered_json::array();
  for (const CollisionEvent& c : s.collisions) {
    collision_events.push_back({{"step", c.step}, {"collider", c.collider}, {"victim", c.victim}, {"lane", c.lane_id}});
  }
  nlohmann::ordered_json stations = nlohmann::ordered_json::array();
  for (const BaseStation& bs : s.base_stations) stations.push_back({{"id", bs.id}, {"x_m", bs.x_m}, {"y_m", bs.y_m}});
  const nlohmann::ordered_json summary = {
      {"scenario", s.scenario},
      {"scenario_file", s.scenario_file.filename().string()},
      {"method", s.method},
      {"seed", s.seed},
      {"steps", s.steps_done},
      {"steps_planned", s.steps_planned},
      {"step_length_s", s.step_length_s},
      {"completed", s.completed},
      {"failure", s.failure},
      {"sumo", {{"backend", s.sumo_backend}, {"version", s.sumo_version}}},
      {"vehicles", vehicles},
      {"base_stations", stations},
      {"total_cost", Number(total_cost)},
      {"collisions", s.collisions.size()},
      {"collision_events", collision_events},
      {"speed_clamps", s.speed_clamps},
      {"fallbacks", s.fallbacks},
      {"bound_violations", s.bound_violations},
      {"max_violation", s.max_violation},
      {"prediction_failures", s.prediction_failures},
      {"wall_s", s.wall_s},
      {"real_time_factor", Number(s.real_time_factor)},
  };
  nlohmann::ordered_json full = summary;
  if (s.network) {
    for (auto it = s.network->begin(); it != s.network->end(); ++it) full["network_" + it.key()] = it.value();
  }
  auto stats = [](const std::vector<double>& samples) {
    return samples.empty() ? nlohmann::ordered_json()
                           : nlohmann::ordered_json{{"median", Median(samples)}, {"p95", Quantile(samples, 0.95)}};
  };
  full["timing"] = {{"dmpc_ms", stats(s.dmpc_ms)},
                    {"rpnc_ms", stats(s.rpnc_ms)},
                    {"wall_s", s.wall_s},
                    {"real_time_factor", Number(s.real_time_factor)}};
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw RuntimeFailure("cannot write " + path.string());
  out << full.dump(2) << '\n';
}

}  // namespace tandem::sim
