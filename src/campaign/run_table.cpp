#include "campaign/run_table.h"

#include <charconv>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"

namespace tandem::campaign {
namespace {

std::string FileText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// FNV-1a, 64 bits: a stable name for a text, not a security measure.
std::string Hash(const std::string& text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) hash = (hash ^ c) * 0x100000001b3ULL;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

// A grid value in its column: a number where it reads as one.
Cell ValueCell(const std::string& text) {
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec == std::errc() && result.ptr == text.data() + text.size()) return value;
  return text;
}

Cell NumberOf(const nlohmann::json& json, const char* key) {
  if (!json.contains(key) || !json.at(key).is_number()) return std::monostate{};
  if (json.at(key).is_number_integer()) return json.at(key).get<std::int64_t>();
  return json.at(key).get<double>();
}

const std::vector<Column> kHead = {{"run_id", "TEXT"}, {"variant", "TEXT"}, {"seed", "INTEGER"}, {"method", "TEXT"}};
const std::vector<Column> kResult = {{"status", "TEXT"},          {"reason", "TEXT"},        {"exit_code", "INTEGER"},
                                     {"completed", "INTEGER"},    {"steps_done", "INTEGER"}, {"total_cost", "REAL"},
                                     {"state_cost_total", "REAL"}};
// The health block's counts (docs/outputs.md "health"), one column each.
constexpr const char* kHealthCounts[] = {
    "background_collisions", "emergency_brakes", "sumo_interventions",   "teleports",
    "speed_clamps",          "leader_stalls",    "red_light_violations", "platoon_splits"};
const std::vector<Column> kTail = {{"collisions", "INTEGER"},
                                   {"health_clean", "INTEGER"},
                                   {"background_collisions", "INTEGER"},
                                   {"emergency_brakes", "INTEGER"},
                                   {"sumo_interventions", "INTEGER"},
                                   {"teleports", "INTEGER"},
                                   {"speed_clamps", "INTEGER"},
                                   {"leader_stalls", "INTEGER"},
                                   {"red_light_violations", "INTEGER"},
                                   {"platoon_splits", "INTEGER"},
                                   {"fallbacks", "INTEGER"},
                                   {"bound_violations", "INTEGER"},
                                   {"prediction_failures", "INTEGER"},
                                   {"safety_brakes", "INTEGER"},
                                   {"tau_bar_exceeded", "INTEGER"},
                                   {"peak_spacing_error_m", "REAL"},
                                   {"on_time_fraction", "REAL"},
                                   {"wall_s", "REAL"},
                                   {"host", "TEXT"},
                                   {"run_dir", "TEXT"}};

nlohmann::json SummaryOf(const RunOutcome& outcome) {
  if (outcome.summary_json.empty()) return nlohmann::json::object();
  nlohmann::json summary = nlohmann::json::parse(outcome.summary_json, nullptr, false);
  return summary.is_discarded() ? nlohmann::json::object() : summary;
}

void CreateLongTables(ResultsDb& db) {
  db.Execute("CREATE TABLE run_params (run_id TEXT, path TEXT, value, PRIMARY KEY (run_id, path))");
  db.Execute(
      "CREATE TABLE vehicle_costs (run_id TEXT, vehicle TEXT, role TEXT, total_cost REAL, state_cost REAL, "
      "PRIMARY KEY (run_id, vehicle))");
}

std::vector<Column> RunColumns(const Campaign& campaign, const std::vector<std::string>& vehicle_ids) {
  std::vector<Column> columns = kHead;
  for (const std::string& path : campaign.GridPaths()) columns.push_back({path, ""});  // any type: numbers or text
  columns.insert(columns.end(), kResult.begin(), kResult.end());
  for (const std::string& id : vehicle_ids) columns.push_back({"cost_" + id, "REAL"});
  columns.insert(columns.end(), kTail.begin(), kTail.end());
  return columns;
}

}  // namespace

std::vector<std::filesystem::path> InputFiles(const Campaign& campaign, const std::vector<Variant>& variants) {
  std::vector<std::filesystem::path> files = {campaign.scenario_file};
  auto add = [&](const std::filesystem::path& file) {
    if (!file.empty() && std::find(files.begin(), files.end(), file) == files.end()) files.push_back(file);
  };
  for (const Variant& variant : variants) {
    ScenarioLoadOptions options = LoadOptionsOf(campaign, variant);
    options.check_sumo_network = false;  // the files are what matters here, not their checks
    const Scenario scenario = LoadScenario(campaign.scenario_file, options);
    add(scenario.sumo.network_file);
    for (const auto& file : scenario.sumo.additional_files) add(file);
    for (const auto& file : scenario.sumo.route_files) add(file);
  }
  return files;
}

std::string InputsFingerprint(const std::vector<std::filesystem::path>& files) {
  std::string text;
  for (const auto& file : files) text += file.string() + "\n" + FileText(file) + "\n--\n";
  return Hash(text);
}

std::string Fingerprint(const Campaign& campaign, const std::string& inputs, const std::vector<RunSpec>& runs) {
  std::string text = FileText(campaign.file) + "\n--\n" + inputs + "\n--\n";
  for (const RunSpec& run : runs) text += run.run_id + "\n";
  return Hash(text);
}

CampaignTables PrepareTables(ResultsDb& db, const Campaign& campaign, const std::vector<Variant>& variants,
                             const std::vector<RunSpec>& runs, const std::string& inputs) {
  CampaignTables tables;
  const std::string fingerprint = Fingerprint(campaign, inputs, runs);
  if (db.HasTable("campaign")) {
    const auto stored = db.Query("SELECT value FROM campaign WHERE key='fingerprint'");
    if (stored.empty() || std::get<std::string>(stored.front().front()) != fingerprint) {
      throw InputError(
          "the campaign folder holds another campaign, or this one's campaign file, scenario, network or "
          "other input file changed since it started; expected the same files (use a new --out, or --force to "
          "start again)");
    }
    // A campaign started before schema version 2 gains the long tables
    // now; its earlier runs have rows in `runs` only.
    if (!db.HasTable("run_params")) CreateLongTables(db);
    tables.run_columns = db.ColumnNames("runs");
    for (const std::string& column : tables.run_columns) {
      if (column.rfind("cost_", 0) == 0) tables.vehicle_ids.push_back(column.substr(5));
    }
    return tables;
  }
  const Scenario scenario = LoadScenario(campaign.scenario_file, LoadOptionsOf(campaign, variants.front()));
  tables.vehicle_ids = VehicleIds(scenario);
  db.Execute("BEGIN");
  db.CreateTable("campaign", {{"key", "TEXT"}, {"value", "TEXT"}}, "key");
  const std::vector<std::string> pair = {"key", "value"};
  db.Insert("campaign", pair, {std::string("name"), campaign.name});
  db.Insert("campaign", pair, {std::string("schema_version"), static_cast<std::int64_t>(kSchemaVersion)});
  db.Insert("campaign", pair, {std::string("fingerprint"), fingerprint});
  db.Insert("campaign", pair, {std::string("campaign_file"), FileText(campaign.file)});
  db.Insert("campaign", pair, {std::string("scenario_file"), campaign.scenario_file.string()});
  db.Insert("campaign", pair, {std::string("scenario_text"), FileText(campaign.scenario_file)});
  db.Insert("campaign", pair, {std::string("runs"), static_cast<std::int64_t>(runs.size())});
  std::vector<Column> variant_columns = {{"variant", "TEXT"}, {"label", "TEXT"}};
  std::vector<std::string> variant_names = {"variant", "label"};
  for (const std::string& path : campaign.GridPaths()) {
    variant_columns.push_back({path, ""});
    variant_names.push_back(path);
  }
  db.CreateTable("variants", variant_columns, "variant");
  for (const Variant& variant : variants) {
    Row row = {variant.id, variant.Label()};
    for (const auto& [path, value] : variant.values) row.push_back(ValueCell(value));
    db.Insert("variants", variant_names, row);
  }
  const std::vector<Column> columns = RunColumns(campaign, tables.vehicle_ids);
  db.CreateTable("runs", columns, "run_id");
  CreateLongTables(db);
  db.Execute("COMMIT");
  for (const Column& column : columns) tables.run_columns.push_back(column.name);
  return tables;
}

std::vector<std::string> ForgetRunsFailedFromOutside(ResultsDb& db) {
  // Reasons that say nothing of the run itself: a lock left by a process
  // that was killed, a file missing for a moment, an executable being rebuilt.
  static const char* const kOutside[] = {"another tandem run is writing into this folder",
                                         "cannot start the tandem executable", "No such file or directory"};
  std::vector<std::string> forgotten;
  for (const Row& row : db.Query("SELECT run_id, reason FROM runs WHERE status != 'ok'")) {
    const std::string reason = std::holds_alternative<std::string>(row[1]) ? std::get<std::string>(row[1]) : "";
    for (const char* outside : kOutside) {
      if (reason.find(outside) == std::string::npos) continue;
      forgotten.push_back(std::get<std::string>(row[0]));
      break;
    }
  }
  for (const std::string& id : forgotten) {
    std::string quoted;
    for (char c : id) quoted.append(c == '\'' ? 2 : 1, c);
    for (const char* table : {"runs", "run_params", "vehicle_costs"}) {
      db.Execute(std::string("DELETE FROM ") + table + " WHERE run_id = '" + quoted + "'");
    }
  }
  return forgotten;
}

std::set<std::string> RecordedRunIds(ResultsDb& db) {
  std::set<std::string> ids;
  for (const Row& row : db.Query("SELECT run_id FROM runs")) ids.insert(std::get<std::string>(row.front()));
  return ids;
}

LongRows RunLongRows(const Variant& variant, const RunSpec& run, const RunOutcome& outcome) {
  LongRows rows;
  for (const auto& [path, value] : variant.values) rows.params.push_back({run.run_id, path, ValueCell(value)});
  const nlohmann::json summary = SummaryOf(outcome);
  if (!summary.contains("vehicles")) return rows;
  for (const auto& vehicle : summary.at("vehicles")) {
    const auto role = vehicle.find("role");
    rows.vehicle_costs.push_back({run.run_id, vehicle.at("id").get<std::string>(),
                                  role != vehicle.end() && role->is_string() ? Cell{role->get<std::string>()} : Cell{},
                                  NumberOf(vehicle, "cost"), NumberOf(vehicle, "state_cost")});
  }
  return rows;
}

void InsertRun(ResultsDb& db, const CampaignTables& tables, const Variant& variant, const RunSpec& run,
               const RunOutcome& outcome, const std::string& run_dir) {
  const LongRows long_rows = RunLongRows(variant, run, outcome);
  db.Execute("BEGIN");
  try {
    db.Insert("runs", tables.run_columns, RunRow(tables, variant, run, outcome, run_dir));
    for (const Row& row : long_rows.params) db.Insert("run_params", {"run_id", "path", "value"}, row);
    for (const Row& row : long_rows.vehicle_costs) {
      db.Insert("vehicle_costs", {"run_id", "vehicle", "role", "total_cost", "state_cost"}, row);
    }
  } catch (...) {
    db.Execute("ROLLBACK");
    throw;
  }
  db.Execute("COMMIT");
}

Row RunRow(const CampaignTables& tables, const Variant& variant, const RunSpec& run, const RunOutcome& outcome,
           const std::string& run_dir) {
  const nlohmann::json summary = SummaryOf(outcome);
  std::map<std::string, Cell> cells;
  cells["run_id"] = run.run_id;
  cells["variant"] = variant.id;
  cells["seed"] = static_cast<std::int64_t>(run.seed);
  cells["method"] = run.method;
  for (const auto& [path, value] : variant.values) cells[path] = ValueCell(value);
  cells["status"] = RunStatusName(outcome.status);
  cells["reason"] = outcome.reason;
  cells["exit_code"] = static_cast<std::int64_t>(outcome.exit_code);
  if (summary.contains("completed"))
    cells["completed"] = static_cast<std::int64_t>(summary.at("completed").get<bool>());
  cells["steps_done"] = NumberOf(summary, "steps");
  cells["total_cost"] = NumberOf(summary, "total_cost");
  cells["state_cost_total"] = NumberOf(summary, "total_state_cost");
  if (summary.contains("vehicles")) {
    double peak = -1.0;  // the largest follower's max_abs_spacing_error_m: string behaviour in one number
    for (const auto& vehicle : summary.at("vehicles")) {
      cells["cost_" + vehicle.at("id").get<std::string>()] = NumberOf(vehicle, "cost");
      const auto error = vehicle.find("max_abs_spacing_error_m");
      if (error != vehicle.end() && error->is_number()) peak = std::max(peak, error->get<double>());
    }
    if (peak >= 0.0) cells["peak_spacing_error_m"] = peak;
  }
  for (const char* key : {"collisions", "fallbacks", "bound_violations", "prediction_failures", "safety_brakes"})
    cells[key] = NumberOf(summary, key);
  if (summary.contains("health") && summary.at("health").is_object()) {
    const auto& health = summary.at("health");
    if (health.contains("clean")) cells["health_clean"] = static_cast<std::int64_t>(health.at("clean").get<bool>());
    for (const char* key : kHealthCounts) cells[key] = NumberOf(health, key);
  }
  if (summary.contains("tau_bar_exceeded")) {
    std::int64_t breaches = 0;
    for (const auto& [flow, count] : summary.at("tau_bar_exceeded").items()) breaches += count.get<std::int64_t>();
    cells["tau_bar_exceeded"] = breaches;
  }
  if (summary.contains("network_packets") && summary.at("network_packets").is_object()) {
    cells["on_time_fraction"] = NumberOf(summary.at("network_packets"), "on_time_fraction");
  }
  cells["wall_s"] = outcome.wall_s;
  cells["host"] = outcome.host;
  cells["run_dir"] = run_dir;
  Row row;
  for (const std::string& column : tables.run_columns) {
    const auto found = cells.find(column);
    row.push_back(found == cells.end() ? Cell{} : found->second);
  }
  return row;
}

}  // namespace tandem::campaign
