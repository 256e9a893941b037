#include "sim/model_plant.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/stats.h"
#include "core/vehicle_model.h"
#include "sim/network_outputs.h"
#include "sim/network_setup.h"
#include "sim/progress.h"
#include "sim/reference_signal.h"
#include "sim/run_outputs.h"

namespace tandem::sim {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kViolationTolerance = 1e-6;

}  // namespace

MethodResult RunModelPlant(const Scenario& scenario, DmpcMethod method, const ModelPlantOptions& options) {
  std::filesystem::create_directories(options.out_dir);
  NetworkSetup setup = BuildNetworkSetup(scenario);
  network::RpncNetwork network(setup.topology, setup.config, scenario.seed);
  DmpcPlatoon platoon(scenario, method, setup.config.flows, options.qp_backend);
  const DoubleIntegrator model(scenario.step_length_s);

  struct Vehicle {
    const VehicleSpec* spec;
    const Platoon* platoon;
    int predecessor;
  };
  std::vector<Vehicle> vehicles;
  std::vector<PlantState> states;
  for (const Platoon& p : scenario.platoons) {
    for (std::size_t i = 0; i < p.vehicles.size(); ++i) {
      vehicles.push_back({&p.vehicles[i], &p, i == 0 ? -1 : static_cast<int>(vehicles.size()) - 1});
      states.push_back({p.vehicles[i].initial_position_m, p.vehicles[i].initial_speed_mps});
    }
  }
  std::vector<network::NodePosition> positions(setup.topology.nodes().size());
  for (std::size_t b = 0; b < setup.base_station_positions.size(); ++b) {
    positions[vehicles.size() + b] = setup.base_station_positions[b];
  }

  MethodResult result;
  result.method = DmpcMethodName(method);
  MetricsAccumulator metrics(scenario.platoons, scenario.control.weights, scenario.step_length_s);
  StepsCsv steps_csv(options.out_dir / "steps.csv");
  TimingCsv timing_csv(options.out_dir / "timing.csv");
  const auto& box = scenario.control.relative_state_bounds;
  ProgressBar progress(scenario.name + " " + result.method, scenario.steps, options.show_progress);
  // The leader's reference trajectory, for its deviation.
  std::vector<LeaderReference> references(vehicles.size());
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    if (vehicles[i].predecessor < 0) references[i] = ReferenceOf(scenario, *vehicles[i].spec);
  }

  const std::size_t flows = setup.config.flows.size();
  for (int k = 0; k < scenario.steps; ++k) {
    std::vector<std::optional<int>> held(flows);
    for (std::size_t f = 0; f < flows; ++f) held[f] = network.NewestDeliveredSentStep(static_cast<int>(f));
    for (std::size_t v = 0; v < vehicles.size(); ++v) positions[v] = {states[v].position_m, 0.0};
    network.Step(k, positions);
    const double rpnc_ms = network.step_stats().back().solve_ms;
    const std::vector<VehicleControl> controls = platoon.Step(k, states, held, &network);

    for (std::size_t i = 0; i < vehicles.size(); ++i) {
      const VehicleControl& c = controls[i];
      const double u = c.decision.input_mps2;
      StepRecord record;
      record.k = k;
      record.time_s = k * scenario.step_length_s;
      record.sumo_time_s = kNan;
      record.vehicle = vehicles[i].spec->id;
      record.platoon = vehicles[i].platoon->id;
      record.method = result.method;
      record.position_m = states[i].position_m;
      record.speed_mps = states[i].speed_mps;
      record.accel_mps2 = u;
      record.x_m = states[i].position_m;
      record.y_m = 0.0;
      record.angle_deg = 90.0;
      record.lane = "model";
      record.lane_position_m = states[i].position_m;
      record.stage1_status = control::StageStatusName(c.decision.stage1);
      record.stage2_status = control::StageStatusName(c.decision.stage2);
      timing_csv.Write(k, record.vehicle, c.decision.stage1_ms, c.decision.stage2_ms, rpnc_ms);
      if (vehicles[i].predecessor >= 0) record.prediction_failed = c.prediction_failed ? 1 : 0;
      record.tau_out_steps = c.tau_out_steps;
      record.promise_half_width_mps2 = c.decision.box.size() > 1 ? c.decision.box[1] : 0.0;
      result.dmpc_ms.push_back(c.decision.stage1_ms + c.decision.stage2_ms);
      if (c.decision.stage1 != control::StageStatus::kSolved) ++result.fallbacks;
      if (c.prediction_failed) ++result.prediction_failures;

      StepDeviation deviation;
      deviation.accel_mps2 = u;
      if (vehicles[i].predecessor < 0) {
        const auto kk = static_cast<std::size_t>(k);
        deviation.position_error_m = states[i].position_m - references[i].states[kk].position_m;
        deviation.speed_error_mps = states[i].speed_mps - references[i].states[kk].speed_mps;
        deviation.input_error_mps2 = u - references[i].inputs[kk];
        deviation.gap_m = kNan;
        record.gap_m = kNan;
        record.reference_accel_mps2 = references[i].inputs[kk];
      } else {
        const auto pred = static_cast<std::size_t>(vehicles[i].predecessor);
        const double gap = states[pred].position_m - vehicles[pred].spec->length_m - states[i].position_m;
        deviation.position_error_m = gap - scenario.control.desired_gap_m;
        deviation.speed_error_mps = states[pred].speed_mps - states[i].speed_mps;
        deviation.input_error_mps2 = u;
        deviation.gap_m = gap;
        record.gap_m = gap;
        record.reference_accel_mps2 = kNan;
        record.info_age_used = c.info_age_used;
        record.predicted_age_head = c.predicted_age_head;
        if (gap < 0.0) ++result.collisions;
        const double excess = std::max(std::abs(deviation.position_error_m) - box.position_m,
                                       std::abs(deviation.speed_error_mps) - box.speed_mps);
        if (excess > kViolationTolerance) {
          ++result.bound_violations;
          result.max_violation = std::max(result.max_violation, excess);
        }
      }
      record.tracking_error = deviation.position_error_m;
      metrics.Add(i, deviation);
      steps_csv.Write(record);
    }
    for (std::size_t i = 0; i < vehicles.size(); ++i) {
      const VehicleState next = model.Step({states[i].position_m, states[i].speed_mps}, controls[i].decision.input_mps2);
      states[i] = {next.position_m, next.speed_mps};
    }
    progress.Update(k + 1);
  }

  result.vehicles = metrics.Finish();
  for (const VehicleMetrics& v : result.vehicles) result.total_cost += v.cost;
  WritePacketsCsv(options.out_dir / "packets.csv", network);
  WriteHopsCsv(options.out_dir / "hops.csv", network);
  const nlohmann::ordered_json vehicles_json = CostsJson(result.vehicles);
  nlohmann::ordered_json summary = {
      {"scenario", scenario.name},     {"method", result.method},
      {"plant", "model"},              {"seed", scenario.seed},
      {"steps", scenario.steps},       {"step_length_s", scenario.step_length_s},
      {"vehicles", vehicles_json},     {"total_cost", result.total_cost},
      {"collisions", result.collisions}, {"bound_violations", result.bound_violations},
      {"max_violation", result.max_violation}, {"fallbacks", result.fallbacks},
      {"prediction_failures", result.prediction_failures},
      {"network", NetworkSummary(network)},
      {"timing", {{"dmpc_ms", {{"median", Median(result.dmpc_ms)}, {"p95", Quantile(result.dmpc_ms, 0.95)}}}}},
  };
  std::ofstream out(options.out_dir / "summary.json", std::ios::binary | std::ios::trunc);
  if (!out) throw RuntimeFailure("cannot write " + (options.out_dir / "summary.json").string());
  out << summary.dump(2) << '\n';
  return result;
}

}  // namespace tandem::sim
