#pragma once

#include <chrono>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "scenario/scenario.h"
#include "sim/parts/controllers.h"
#include "sim/parts/network.h"
#include "sim/parts/plant.h"
#include "sim/parts/platoon_members.h"
#include "sim/record/metrics.h"
#include "sim/record/run_summary.h"
#include "sim/record/step_files.h"

namespace tandem::sim {

// A follower-step is outside the relative-state box when its error exceeds
// the bound by more than this (rounding in the plant's arithmetic).
constexpr double kViolationTolerance = 1e-6;

// The gap a follower's controller tracks: constant (the scenario's desired
// gap) or growing with its own speed (Ploeg's time headway).
struct SpacingPolicy {
  double constant_m{};
  double headway_s{0.0};
  double DesiredGap(double speed_mps) const { return constant_m + headway_s * speed_mps; }
};

// The one recorder of a run: steps.csv, timing.csv, the performance
// measure, the violations and collisions, and at the end packets.csv,
// hops.csv and summary.json (docs/outputs.md).
class Recorder {
 public:
  // `spacing`: what the method's followers track, for the performance
  // measure; the measure at the scenario's desired gap is kept too.
  Recorder(const Scenario& scenario, const std::vector<Member>& members, const std::filesystem::path& out_dir,
           std::string method, std::string plant, SpacingPolicy spacing);

  void SetPlantInfo(const std::string& backend, const std::string& version);
  // The contacts in the state of step k; a pair counts once per contact.
  void NoteContacts(int k, const std::vector<Contact>& contacts);
  // Step k's rows: what was observed, commanded and applied. Once written,
  // the step counts as done, also if the plant fails right after.
  void Record(int k, double state_time_s, const std::vector<VehicleObservation>& observed,
              const std::vector<VehicleCommand>& commands, const std::vector<double>& applied,
              std::optional<double> rpnc_ms);
  void NoteSpeedClamp() { ++summary_.health.speed_clamps; }
  RunSummary::PhaseTotals& phases() { return summary_.phases; }
  // What the plant did since the last step (arrived at step k); false when
  // a member has left the simulation: the run ends there.
  bool NoteEvents(int k, const PlantEvents& events);
  // Writes the network's files (where it keeps any) and summary.json;
  // `failure` is empty for a run that completed.
  const RunSummary& Finish(Network& network, const std::string& failure);

 private:
  StepRecord RowOf(int k, double state_time_s, std::size_t i, const std::vector<VehicleObservation>& observed,
                   double applied, const std::optional<TrafficReference>& traffic_reference);
  void NoteDmpc(int k, std::size_t i, const DmpcTrace& trace, StepRecord& row);
  void NoteTauBar(std::size_t i, const std::optional<int>& age);
  void NoteStill(std::size_t i, bool still);  // a leader below kStallSpeedMps, no traffic holding it
  void NoteCutIn(std::size_t i, const VehicleObservation& observed);

  const Scenario& scenario_;
  const std::vector<Member>& members_;
  std::filesystem::path out_dir_;
  std::chrono::steady_clock::time_point start_;
  RunSummary summary_;
  SpacingPolicy spacing_;
  MetricsAccumulator metrics_;
  MetricsAccumulator scenario_gap_metrics_;  // followers against the scenario's desired gap
  StepsCsv steps_csv_;
  TimingCsv timing_csv_;
  std::optional<RpncTimingCsv> rpnc_timing_csv_;  // opened at the first step with a network
  std::set<std::pair<std::string, std::string>> touching_;
  std::vector<int*> breach_counters_;  // per member: its flow's tau_bar_exceeded entry (std::map keeps it in place)
  std::vector<int> breach_guarantees_;
  std::vector<int> still_steps_;  // per member: steps in a row below kStallSpeedMps (leaders only)
  std::vector<char> cut_in_;      // per member: a vehicle between it and its predecessor at the last step
  std::vector<char> split_;       // per member: a light or junction between it and its predecessor at the last step
};

}  // namespace tandem::sim
