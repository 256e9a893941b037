#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/qp/qp_problem.h"
#include "core/stats.h"
#include "scenario/scenario.h"
#include "sim/record/metrics.h"
#include "sim/record/run_health.h"

namespace tandem::sim {

struct CollisionEvent {
  int step{};
  std::string collider;
  std::string victim;
  std::string lane_id;
};

// The one result of a run, whatever its plant and method: what summary.json
// says (docs/outputs.md), and what compare tabulates.
struct RunSummary {
  std::string scenario;
  std::filesystem::path scenario_file;
  std::string method;
  std::string plant;  // "sumo" or "model"
  std::uint64_t seed{};
  int steps_planned{};
  int steps_done{};
  double step_length_s{};
  std::string sumo_backend;  // empty on the model plant
  std::string sumo_version;
  std::vector<VehicleMetrics> vehicles;
  std::vector<BaseStation> base_stations;  // where the scenario puts them, for renderers
  std::vector<CollisionEvent> collisions;
  RunHealth health;        // collisions by kind, SUMO's interventions, stalls, the route's end
  int fallbacks{};         // DMPC vehicle-steps that needed the soft re-solve or the previous plan
  int bound_violations{};  // follower-steps outside the relative-state box
  double max_violation{};
  int prediction_failures{};  // follower-steps holding older information than counted on
  int safety_brakes{};        // follower-steps whose safety brake lowered the planned input (docs/method.md 2.6b)
  // Per flow ("from->to"): follower-steps whose newest information from its
  // predecessor was older than the flow's guarantee (tau_bar, or the pinned
  // delay): the paper's assumption d <= tau_bar broken (docs/method.md 1.6).
  std::map<std::string, int> tau_bar_exceeded;
  // Stage-1 fallbacks by the QP status that caused them: "infeasible"
  // (the hard box), "iteration_limit" (a capped solve), "numerical_error".
  std::map<control::QpStatus, int> fallbacks_by_reason{{control::QpStatus::kInfeasible, 0},
                                                       {control::QpStatus::kIterationLimit, 0},
                                                       {control::QpStatus::kNumericalError, 0}};
  // Timings in fixed memory (core/stats.h), however long the run:
  TimingSketch dmpc_ms;         // per follower per step, both stages
  TimingSketch leader_dmpc_ms;  // per leader per step (its QP and the closed-form stage 2)
  TimingSketch rpnc_ms;         // per step
  // Wall time of each phase of the loop (docs/architecture.md), summed over
  // the steps, in ms: where a run's time goes (docs/benchmarks.md).
  struct PhaseTotals {
    double observe_ms{};  // the plant's state and contacts
    double plan_ms{};     // the network's Plan (R-PNC)
    double decide_ms{};   // the controllers (the DMPCs)
    double send_ms{};     // the network's Send and the deliveries
    double record_ms{};   // commands and the recorder's rows
    double advance_ms{};  // the plant's step (SUMO)
  } phases;
  std::optional<nlohmann::ordered_json> network;  // NetworkSummary, where a network ran
  bool completed{false};
  std::string failure;  // why the run stopped early, when it did
  double wall_s{};
  double real_time_factor{};  // simulated time / wall time

  double total_cost() const;
  double total_cost_scenario_gap() const;
  double total_state_cost() const;  // the state-only measure (docs/method.md 2.7)
};

// summary.json: the one schema, for every plant and method (docs/outputs.md).
void WriteSummaryJson(const std::filesystem::path& path, const RunSummary& summary);

// One method's entry in a compare folder's comparison.json (docs/outputs.md).
nlohmann::ordered_json ComparisonEntryJson(const RunSummary& summary);

void WriteJsonFile(const std::filesystem::path& path, const nlohmann::ordered_json& json);

}  // namespace tandem::sim
