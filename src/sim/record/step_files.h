#pragma once

#include <filesystem>
#include <limits>
#include <optional>
#include <string>

#include "core/csv_writer.h"

namespace tandem::sim {

// The version of steps.csv's columns; docs/outputs.md keeps the changelog.
constexpr int kStepsSchemaVersion = 2;

// One row of steps.csv: one vehicle at step k (docs/outputs.md). Fields that
// do not apply (a leader's gap) are NaN and written as empty cells.
struct StepRecord {
  int k{};
  double time_s{};
  double sumo_time_s{};
  std::string vehicle;
  std::string platoon;
  std::string method;
  double position_m{};
  double speed_mps{};
  double accel_mps2{};
  double length_m{};
  double gap_m{};
  double gap_error_m{std::numeric_limits<double>::quiet_NaN()};        // followers: gap_m - desired_gap_m
  double reference_error_m{std::numeric_limits<double>::quiet_NaN()};  // leaders: position_m - reference position
  double reference_accel_mps2{};
  double x_m{};
  double y_m{};
  double angle_deg{};
  std::string lane;
  double lane_position_m{};
  // DMPC methods only; empty cells for cacc.
  std::optional<int> info_age_used;
  std::optional<int> predicted_age_head;
  std::optional<int> tau_out_steps;
  double promise_half_width_mps2{std::numeric_limits<double>::quiet_NaN()};
  std::string stage1_status;
  std::string stage2_status;
  std::optional<int> prediction_failed;  // 1: it held older information than it had counted on
  std::optional<int> safety_braked;      // 1: its safety brake lowered the planned input (docs/method.md 2.6b)
  double desired_gap_m{std::numeric_limits<double>::quiet_NaN()};  // followers: the gap its controller tracks
  // followers: the radar's gap to a vehicle that cut in ahead of it (docs/method.md 2.8)
  double cut_in_gap_m{std::numeric_limits<double>::quiet_NaN()};
};

class StepsCsv {
 public:
  explicit StepsCsv(const std::filesystem::path& path);
  void Write(const StepRecord& record);

 private:
  CsvWriter writer_;
};

// timing.csv: the wall-clock solve times of each vehicle's DMPC, kept out of
// steps.csv so that steps.csv is byte-identical for the same seed. The
// network's time per step is in rpnc_timing.csv (RpncTimingCsv), once.
class TimingCsv {
 public:
  explicit TimingCsv(const std::filesystem::path& path);
  void Write(int k, const std::string& vehicle, double stage1_ms, double stage2_ms);

 private:
  CsvWriter writer_;
};

// rpnc_timing.csv: R-PNC's wall-clock time per step (plan and schedule).
class RpncTimingCsv {
 public:
  explicit RpncTimingCsv(const std::filesystem::path& path);
  void Write(int k, double rpnc_ms);

 private:
  CsvWriter writer_;
};

}  // namespace tandem::sim
