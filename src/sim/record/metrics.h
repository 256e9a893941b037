#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace tandem::sim {

// One vehicle's deviations at one step, in the coordinates of J1
// (docs/method.md 2.1 and 2.7). For a follower: from its predecessor, shifted by
// the desired gap. For a leader: from the state trajectory its input
// reference generates, and of its input from that reference.
struct StepDeviation {
  double position_error_m{};
  double speed_error_mps{};
  double input_error_mps2{};  // follower: its input; leader: input minus reference
  double accel_mps2{};        // the applied acceleration
  double gap_m{};             // bumper to bumper; NaN for a leader
};

// Per-vehicle performance over a run. `cost` is docs/method.md 2.7's performance
// measure: the sum over the run of the weighted quadratic deviations of J1.
struct VehicleMetrics {
  std::string id;
  bool is_leader{false};
  double cost{};               // state_cost + input_cost
  double cost_scenario_gap{};  // the same with the scenario's desired gap, for methods that track another
  double state_cost{};         // sum of q_p e_p^2 + q_v e_v^2
  double input_cost{};         // sum of r e_u^2
  double rms_spacing_error_m{};
  double max_abs_spacing_error_m{};
  double min_gap_m{};
  double rms_accel_mps2{};
  double rms_jerk_mps3{};
  // max |e_i| / max |e_{i-1}| against the follower ahead; below 1 means the
  // error shrinks along the platoon (string stability). NaN where undefined.
  double spacing_error_amplification{};
};

class MetricsAccumulator {
 public:
  MetricsAccumulator(const std::vector<Platoon>& platoons, const CostWeights& weights, double step_length_s);

  void Add(std::size_t vehicle_index, const StepDeviation& deviation);
  std::vector<VehicleMetrics> Finish() const;

 private:
  struct Running {
    VehicleMetrics metrics;
    long samples{0};
    double sum_sq_spacing{0.0};
    double sum_sq_accel{0.0};
    double sum_sq_jerk{0.0};
    double previous_accel{0.0};
    int predecessor_index{-1};  // the follower ahead in the same platoon, for amplification
  };
  CostWeights weights_;
  double step_length_s_;
  std::vector<Running> running_;
};

}  // namespace tandem::sim
