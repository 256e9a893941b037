#include "render/run_data.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"
#include "render/table_file.h"

namespace tandem::render {
namespace {

nlohmann::ordered_json ReadJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open (is this a Tandem run folder?)");
  try {
    return nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::exception& error) {
    throw InputError(path.string() + ": malformed JSON: " + error.what());
  }
}

template <typename T>
T Field(const nlohmann::ordered_json& json, const std::filesystem::path& path, const std::string& key) {
  if (!json.contains(key)) throw InputError(path.string() + ": missing key '" + key + "'");
  try {
    return json.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(path.string() + ": key '" + key + "' has the wrong type");
  }
}

std::optional<int> AsStep(const std::optional<double>& value) {
  if (!value) return std::nullopt;
  return static_cast<int>(std::lround(*value));
}

double Nan() { return std::nan(""); }

}  // namespace

namespace {

void ReadSummary(const std::filesystem::path& dir, RunData& run) {
  const auto summary_path = dir / "summary.json";
  const nlohmann::ordered_json summary = ReadJson(summary_path);
  run.scenario = Field<std::string>(summary, summary_path, "scenario");
  run.method = Field<std::string>(summary, summary_path, "method");
  run.step_length_s = Field<double>(summary, summary_path, "step_length_s");
  run.steps = Field<int>(summary, summary_path, "steps");
  const nlohmann::ordered_json vehicles = Field<nlohmann::ordered_json>(summary, summary_path, "vehicles");
  for (auto it = vehicles.begin(); it != vehicles.end(); ++it) {
    const nlohmann::ordered_json& v = *it;
    const double cost = v.contains("cost") && v.at("cost").is_number() ? v.at("cost").get<double>() : 0.0;
    auto number = [&v](const char* key) {
      return v.contains(key) && v.at(key).is_number() ? v.at(key).get<double>() : Nan();
    };
    run.costs.push_back(
        {v.value("id", std::string()), cost, number("max_abs_spacing_error_m"), number("spacing_error_amplification")});
    run.total_cost += cost;
  }
  if (summary.contains("total_state_cost") && summary.at("total_state_cost").is_number()) {
    run.total_state_cost = summary.at("total_state_cost").get<double>();
  }
  if (summary.contains("collision_events") && summary.at("collision_events").is_array()) {
    for (const auto& c : summary.at("collision_events")) {
      run.collisions.push_back(
          {c.value("step", 0), c.value("collider", std::string()), c.value("victim", std::string())});
    }
  }
  if (summary.contains("network_cells") && summary.at("network_cells").is_object()) {
    run.interruption_steps = summary.at("network_cells").value("interruption_steps", 0);
  }
  if (summary.contains("base_stations")) {
    const nlohmann::ordered_json& stations = summary.at("base_stations");
    for (auto it = stations.begin(); it != stations.end(); ++it) {
      run.base_stations.push_back({it->value("id", std::string()), it->value("x_m", 0.0), it->value("y_m", 0.0)});
    }
  }
}

void ReadSteps(const std::filesystem::path& dir, RunData& run) {
  const TableFile steps = TableFile::Read(dir / "steps.csv");
  const std::size_t c_vehicle = steps.Column("vehicle"), c_platoon = steps.Column("platoon"),
                    c_time = steps.Column("time_s"), c_speed = steps.Column("speed_mps"),
                    c_accel = steps.Column("accel_mps2"), c_gap = steps.Column("gap_m"), c_x = steps.Column("x_m"),
                    c_y = steps.Column("y_m"), c_angle = steps.Column("angle_deg");
  const bool has_position = steps.HasColumn("position_m");
  const std::size_t c_position = has_position ? steps.Column("position_m") : 0;
  // Schema 1 (before the split of tracking_error and the _steps suffixes)
  // is still read, so that old run folders can be drawn again.
  const bool schema1 = steps.HasColumn("tracking_error");
  const std::size_t c_gap_error = steps.Column(schema1 ? "tracking_error" : "gap_error_m");
  const std::size_t c_ref_error = steps.Column(schema1 ? "tracking_error" : "reference_error_m");
  const std::string age_column = schema1 ? "info_age_used" : "info_age_used_steps";
  const bool has_age = steps.HasColumn(age_column);
  const std::size_t c_age = has_age ? steps.Column(age_column) : 0;
  const bool has_length = steps.HasColumn("length_m");
  const std::size_t c_length = has_length ? steps.Column("length_m") : 0;
  const bool has_desired = steps.HasColumn("desired_gap_m");
  const std::size_t c_desired = has_desired ? steps.Column("desired_gap_m") : 0;
  std::map<std::string, std::size_t> index;
  for (std::size_t r = 0; r < steps.rows(); ++r) {
    const std::string& id = steps.Text(r, c_vehicle);
    auto found = index.find(id);
    if (found == index.end()) {
      found = index.emplace(id, run.vehicles.size()).first;
      VehicleTrace trace;
      trace.id = id;
      trace.platoon = steps.Text(r, c_platoon);
      trace.leader = steps.Text(r, c_gap).empty();
      if (has_length) trace.length_m = steps.Number(r, c_length);
      run.vehicles.push_back(trace);
    }
    VehicleTrace& t = run.vehicles[found->second];
    t.time_s.push_back(steps.Number(r, c_time));
    t.speed_mps.push_back(steps.Number(r, c_speed));
    t.accel_mps2.push_back(steps.Number(r, c_accel));
    t.gap_m.push_back(steps.OptionalNumber(r, c_gap).value_or(Nan()));
    t.error_m.push_back(steps.Number(r, t.leader ? c_ref_error : c_gap_error));
    t.desired_gap_m.push_back(has_desired ? steps.OptionalNumber(r, c_desired).value_or(Nan()) : Nan());
    t.info_age.push_back(has_age ? steps.OptionalNumber(r, c_age).value_or(Nan()) : Nan());
    t.x_m.push_back(steps.Number(r, c_x));
    t.y_m.push_back(steps.Number(r, c_y));
    t.angle_deg.push_back(steps.Number(r, c_angle));
    t.position_m.push_back(has_position ? steps.Number(r, c_position) : Nan());
  }
}

void ReadCellFiles(const std::filesystem::path& dir, RunData& run) {
  if (std::filesystem::exists(dir / "handovers.csv")) {
    const TableFile table = TableFile::Read(dir / "handovers.csv");
    const std::size_t c_step = table.Column("step"), c_vehicle = table.Column("vehicle"), c_from = table.Column("from"),
                      c_to = table.Column("to");
    for (std::size_t r = 0; r < table.rows(); ++r) {
      run.attachments.push_back({static_cast<int>(table.Number(r, c_step)), table.Text(r, c_vehicle),
                                 table.Text(r, c_from), table.Text(r, c_to)});
    }
  }
  if (std::filesystem::exists(dir / "cells.csv")) {
    const TableFile table = TableFile::Read(dir / "cells.csv");
    const std::size_t c_step = table.Column("step"), c_cell = table.Column("cell"),
                      c_attached = table.Column("attached"), c_interrupted = table.Column("interrupted");
    for (std::size_t r = 0; r < table.rows(); ++r) {
      run.cell_loads.push_back({static_cast<int>(table.Number(r, c_step)), table.Text(r, c_cell),
                                static_cast<int>(table.Number(r, c_attached)),
                                static_cast<int>(table.Number(r, c_interrupted))});
    }
  }
}

void ReadNetworkFiles(const std::filesystem::path& dir, RunData& run) {
  if (std::filesystem::exists(dir / "packets.csv")) {
    const TableFile packets = TableFile::Read(dir / "packets.csv");
    const std::size_t c_flow = packets.Column("flow"), c_sent = packets.Column("sent_step"),
                      c_pred = packets.Column("predicted_arrival_step"), c_arr = packets.Column("arrival_step");
    for (std::size_t r = 0; r < packets.rows(); ++r) {
      run.packets.push_back({packets.Text(r, c_flow), static_cast<int>(packets.Number(r, c_sent)),
                             AsStep(packets.OptionalNumber(r, c_pred)), AsStep(packets.OptionalNumber(r, c_arr))});
    }
  }
  if (std::filesystem::exists(dir / "hops.csv")) {
    const TableFile hops = TableFile::Read(dir / "hops.csv");
    const std::size_t c_packet = hops.Column("packet_id"), c_link = hops.Column("link"),
                      c_groups = hops.Column("groups"), c_start = hops.Column("start_step"),
                      c_reserved = hops.Column("reserved_steps"), c_attempts = hops.Column("attempts"),
                      c_success = hops.Column("success_step");
    for (std::size_t r = 0; r < hops.rows(); ++r) {
      HopRow hop;
      hop.packet_id = static_cast<int>(hops.Number(r, c_packet));
      hop.link = hops.Text(r, c_link);
      std::stringstream groups(hops.Text(r, c_groups));
      for (std::string g; std::getline(groups, g, ';');) hop.groups.push_back(g);
      hop.start_step = static_cast<int>(hops.Number(r, c_start));
      hop.reserved_steps = static_cast<int>(hops.Number(r, c_reserved));
      hop.attempts = static_cast<int>(hops.Number(r, c_attempts));
      hop.success_step = AsStep(hops.OptionalNumber(r, c_success));
      run.hops.push_back(hop);
    }
  }
}

}  // namespace

RunData ReadRun(const std::filesystem::path& dir) {
  RunData run;
  run.dir = dir;
  ReadSummary(dir, run);
  ReadSteps(dir, run);
  ReadNetworkFiles(dir, run);
  ReadCellFiles(dir, run);
  return run;
}

ComparisonData ReadComparison(const std::filesystem::path& dir) {
  ComparisonData data;
  data.dir = dir;
  const auto path = dir / "comparison.json";
  const nlohmann::ordered_json json = ReadJson(path);
  data.scenario = Field<std::string>(json, path, "scenario");
  const nlohmann::ordered_json methods = Field<nlohmann::ordered_json>(json, path, "methods");
  for (auto it = methods.begin(); it != methods.end(); ++it) data.runs.push_back(ReadRun(dir / it.key()));
  if (json.contains("paper")) {
    const nlohmann::ordered_json& paper = json.at("paper");
    for (auto it = paper.begin(); it != paper.end(); ++it) {
      std::vector<double> values = it.value().at("vehicles").get<std::vector<double>>();
      values.push_back(it.value().at("total_cost").get<double>());
      data.paper[it.key()] = values;
    }
  }
  return data;
}

}  // namespace tandem::render
