#include "sim/record/step_files.h"

#include <cmath>

namespace tandem::sim {
namespace {

CsvWriter::Row& AddOptional(CsvWriter::Row& row, double value) {
  return std::isnan(value) ? row.AddEmpty() : row.Add(value);
}

}  // namespace

StepsCsv::StepsCsv(const std::filesystem::path& path)
    : writer_(path, {"k",
                     "time_s",
                     "sumo_time_s",
                     "vehicle",
                     "platoon",
                     "method",
                     "position_m",
                     "speed_mps",
                     "accel_mps2",
                     "length_m",
                     "gap_m",
                     "gap_error_m",
                     "reference_error_m",
                     "reference_accel_mps2",
                     "x_m",
                     "y_m",
                     "angle_deg",
                     "lane",
                     "lane_position_m",
                     "info_age_used_steps",
                     "predicted_age_head_steps",
                     "tau_out_steps",
                     "promise_half_width_mps2",
                     "stage1_status",
                     "stage2_status",
                     "prediction_failed",
                     "desired_gap_m",
                     "cut_in_gap_m",
                     "safety_braked"}) {}

void StepsCsv::Write(const StepRecord& r) {
  CsvWriter::Row row;
  row.Add(r.k).Add(r.time_s).Add(r.sumo_time_s).Add(r.vehicle).Add(r.platoon).Add(r.method);
  row.Add(r.position_m).Add(r.speed_mps).Add(r.accel_mps2).Add(r.length_m);
  AddOptional(row, r.gap_m);
  AddOptional(row, r.gap_error_m);
  AddOptional(row, r.reference_error_m);
  AddOptional(row, r.reference_accel_mps2);
  row.Add(r.x_m).Add(r.y_m).Add(r.angle_deg).Add(r.lane).Add(r.lane_position_m);
  for (const auto& value : {r.info_age_used, r.predicted_age_head, r.tau_out_steps}) {
    value ? row.Add(*value) : row.AddEmpty();
  }
  AddOptional(row, r.promise_half_width_mps2);
  r.stage1_status.empty() ? row.AddEmpty() : row.Add(r.stage1_status);
  r.stage2_status.empty() ? row.AddEmpty() : row.Add(r.stage2_status);
  r.prediction_failed ? row.Add(*r.prediction_failed) : row.AddEmpty();
  AddOptional(row, r.desired_gap_m);
  AddOptional(row, r.cut_in_gap_m);
  r.safety_braked ? row.Add(*r.safety_braked) : row.AddEmpty();
  writer_.Write(row);
}

TimingCsv::TimingCsv(const std::filesystem::path& path) : writer_(path, {"k", "vehicle", "stage1_ms", "stage2_ms"}) {}

void TimingCsv::Write(int k, const std::string& vehicle, double stage1_ms, double stage2_ms) {
  CsvWriter::Row row;
  row.Add(k).Add(vehicle).Add(stage1_ms).Add(stage2_ms);
  writer_.Write(row);
}

RpncTimingCsv::RpncTimingCsv(const std::filesystem::path& path) : writer_(path, {"k", "rpnc_ms"}) {}

void RpncTimingCsv::Write(int k, double rpnc_ms) {
  CsvWriter::Row row;
  row.Add(k).Add(rpnc_ms);
  writer_.Write(row);
}

}  // namespace tandem::sim
