#include "sim/record/recorder.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tandem::sim {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

}  // namespace

Recorder::Recorder(const Scenario& scenario, const std::vector<Member>& members, const std::filesystem::path& out_dir,
                   std::string method, std::string plant, SpacingPolicy spacing)
    : scenario_(scenario),
      members_(members),
      out_dir_(out_dir),
      start_(std::chrono::steady_clock::now()),
      spacing_(spacing),
      metrics_(scenario.platoons, scenario.control.weights, scenario.step_length_s),
      scenario_gap_metrics_(scenario.platoons, scenario.control.weights, scenario.step_length_s),
      steps_csv_(out_dir / "steps.csv"),
      timing_csv_(out_dir / "timing.csv"),
      still_steps_(members.size(), 0),
      cut_in_(members.size(), 0),
      split_(members.size(), 0) {
  summary_.scenario = scenario.name;
  summary_.scenario_file = scenario.source_file;
  summary_.method = std::move(method);
  summary_.plant = std::move(plant);
  summary_.seed = scenario.seed;
  summary_.steps_planned = scenario.steps;
  summary_.step_length_s = scenario.step_length_s;
  summary_.base_stations = scenario.network.base_stations;
  for (const Member& m : members) {
    // Per member: its incoming flow's counter and guarantee, found once.
    breach_counters_.push_back(nullptr);
    breach_guarantees_.push_back(0);
    if (m.is_leader() || !m.flow_in) continue;
    const FlowSpec& flow = scenario.network.flows[*m.flow_in];
    breach_counters_.back() = &summary_.tau_bar_exceeded[flow.from + "->" + flow.to];
    breach_guarantees_.back() = flow.fixed_delay_steps.value_or(scenario.network.tau_bar_steps);
  }
}

void Recorder::SetPlantInfo(const std::string& backend, const std::string& version) {
  summary_.sumo_backend = backend;
  summary_.sumo_version = version;
}

void Recorder::NoteContacts(int k, const std::vector<Contact>& contacts) {
  std::set<std::pair<std::string, std::string>> now;
  for (const Contact& c : contacts) {
    const auto pair = std::minmax(c.collider, c.victim);
    now.insert({pair.first, pair.second});
    if (touching_.count({pair.first, pair.second}) > 0) continue;
    summary_.collisions.push_back({k, c.collider, c.victim, c.lane});
    const auto is_member = [&](const std::string& id) {
      return std::any_of(members_.begin(), members_.end(), [&](const Member& m) { return m.spec->id == id; });
    };
    ++(is_member(c.collider) && is_member(c.victim) ? summary_.health.platoon_collisions
                                                    : summary_.health.background_collisions);
  }
  touching_ = std::move(now);
}

bool Recorder::NoteEvents(int k, const PlantEvents& events) {
  RunHealth& health = summary_.health;
  health.emergency_brakes += static_cast<int>(events.emergency_braking.size());
  health.teleports += static_cast<int>(events.teleported.size());
  health.red_light_violations += static_cast<int>(events.ran_red_light.size());
  for (const auto& [vehicle, deviation_mps] : events.overridden) {
    ++health.sumo_interventions;
    health.max_intervention_mps = std::max(health.max_intervention_mps, deviation_mps);
  }
  if (events.left.empty()) return true;
  health.route_end_vehicle = events.left.front();
  health.route_end_step = k;
  return false;
}

void Recorder::Record(int k, double state_time_s, const std::vector<VehicleObservation>& observed,
                      const std::vector<VehicleCommand>& commands, const std::vector<double>& applied,
                      std::optional<double> rpnc_ms) {
  if (rpnc_ms) {
    summary_.rpnc_ms.Add(*rpnc_ms);
    if (!rpnc_timing_csv_) rpnc_timing_csv_.emplace(out_dir_ / "rpnc_timing.csv");
    rpnc_timing_csv_->Write(k, *rpnc_ms);
  }
  for (std::size_t i = 0; i < members_.size(); ++i) {
    StepRecord row = RowOf(k, state_time_s, i, observed, applied[i], commands[i].traffic_reference);
    if (!members_[i].is_leader() && !observed[i].ahead.empty() &&
        observed[i].ahead.front().kind == SeenAhead::Kind::kVehicle) {
      row.cut_in_gap_m = observed[i].ahead.front().distance_m;
    }
    row.info_age_used = commands[i].info_age_used;
    NoteTauBar(i, commands[i].newest_age);
    if (commands[i].dmpc) NoteDmpc(k, i, *commands[i].dmpc, row);
    steps_csv_.Write(row);
    // Waiting at a red light or behind a standing vehicle is not a stall.
    if (members_[i].is_leader()) NoteStill(i, observed[i].speed_mps < kStallSpeedMps && !commands[i].traffic_capped);
    if (commands[i].traffic_capped) ++summary_.health.traffic_capped_steps;
    NoteCutIn(i, observed[i]);
  }
  summary_.steps_done = k + 1;
}

void Recorder::NoteCutIn(std::size_t i, const VehicleObservation& observed) {
  const bool between = !members_[i].is_leader() && !observed.ahead.empty();
  const bool cut_in = between && observed.ahead.front().kind == SeenAhead::Kind::kVehicle;
  if (cut_in) ++summary_.health.cut_in_steps;
  if (cut_in && !cut_in_[i]) ++summary_.health.cut_ins;
  cut_in_[i] = cut_in;
  // Held at a light or a junction its predecessor drove over: counted
  // when it first is.
  const bool split = between && !cut_in;
  if (split && !split_[i]) ++summary_.health.platoon_splits;
  split_[i] = split;
}

void Recorder::NoteStill(std::size_t i, bool still) {
  int& steps = still_steps_[i];
  steps = still ? steps + 1 : 0;
  const double seconds = steps * scenario_.step_length_s;
  // A stall counts once, when it has lasted kStallSeconds.
  if (steps > 0 && (steps - 1) * scenario_.step_length_s <= kStallSeconds && seconds > kStallSeconds) {
    ++summary_.health.leader_stalls;
  }
  summary_.health.longest_stall_s = std::max(summary_.health.longest_stall_s, seconds);
}

StepRecord Recorder::RowOf(int k, double state_time_s, std::size_t i, const std::vector<VehicleObservation>& observed,
                           double applied, const std::optional<TrafficReference>& traffic_reference) {
  const Member& m = members_[i];
  const VehicleObservation& o = observed[i];
  StepRecord row;
  row.k = k;
  row.time_s = k * scenario_.step_length_s;
  row.sumo_time_s = state_time_s;
  row.vehicle = m.spec->id;
  row.platoon = m.platoon->id;
  row.method = summary_.method;
  row.position_m = o.position_m;
  row.speed_mps = o.speed_mps;
  row.accel_mps2 = applied;
  row.x_m = o.x_m;
  row.y_m = o.y_m;
  row.angle_deg = o.angle_deg;
  row.lane = o.lane;
  row.lane_position_m = o.lane_position_m;
  row.length_m = m.spec->length_m;
  // The deviations of J1 (docs/method.md 2.7): a leader's from its
  // reference trajectory (where traffic moved it, the one it tracked:
  // docs/method.md 2.8), a follower's from its predecessor.
  StepDeviation deviation;
  deviation.accel_mps2 = applied;
  if (m.is_leader()) {
    VehicleState ref = m.reference.StateAt(k);
    double ref_input = m.reference.InputAt(k);
    if (traffic_reference) {
      ref = {traffic_reference->position_m, traffic_reference->speed_mps};
      ref_input = traffic_reference->input_mps2;
    }
    deviation.position_error_m = o.position_m - ref.position_m;
    deviation.speed_error_mps = o.speed_mps - ref.speed_mps;
    deviation.input_error_mps2 = applied - ref_input;
    deviation.gap_m = kNan;
    row.gap_m = kNan;
    row.reference_error_m = deviation.position_error_m;
    row.reference_accel_mps2 = ref_input;
  } else {
    const std::size_t pred = *m.predecessor;
    const double gap_m = observed[pred].position_m - members_[pred].spec->length_m - o.position_m;
    row.desired_gap_m = spacing_.DesiredGap(o.speed_mps);
    deviation.position_error_m = gap_m - row.desired_gap_m;
    deviation.speed_error_mps = observed[pred].speed_mps - o.speed_mps;
    deviation.input_error_mps2 = applied;
    deviation.gap_m = gap_m;
    row.gap_m = gap_m;
    row.gap_error_m = deviation.position_error_m;
    row.reference_accel_mps2 = kNan;
    const auto& box = scenario_.control.relative_state_bounds;
    const double excess = std::max(std::abs(deviation.position_error_m) - box.position_m,
                                   std::abs(deviation.speed_error_mps) - box.speed_mps);
    if (excess > kViolationTolerance) {
      ++summary_.bound_violations;
      summary_.max_violation = std::max(summary_.max_violation, excess);
    }
  }
  metrics_.Add(i, deviation);
  StepDeviation at_scenario_gap = deviation;
  if (!m.is_leader()) at_scenario_gap.position_error_m = deviation.gap_m - scenario_.control.desired_gap_m;
  scenario_gap_metrics_.Add(i, at_scenario_gap);
  return row;
}

void Recorder::NoteDmpc(int k, std::size_t i, const DmpcTrace& trace, StepRecord& row) {
  const control::DmpcDecision& d = trace.decision;
  row.stage1_status = control::StageStatusName(d.stage1);
  row.stage2_status = control::StageStatusName(d.stage2);
  row.tau_out_steps = trace.tau_out_steps;
  row.promise_half_width_mps2 = d.box.size() > 1 ? d.box[1] : 0.0;
  if (!members_[i].is_leader()) {
    row.info_age_used = trace.info_age_used;
    row.predicted_age_head = trace.predicted_age_head;
    row.prediction_failed = trace.prediction_failed ? 1 : 0;
    row.safety_braked = trace.safety_braked ? 1 : 0;
  }
  timing_csv_.Write(k, row.vehicle, d.stage1_ms, d.stage2_ms);
  (members_[i].is_leader() ? summary_.leader_dmpc_ms : summary_.dmpc_ms).Add(d.stage1_ms + d.stage2_ms);
  if (d.stage1 != control::StageStatus::kSolved) {
    ++summary_.fallbacks;
    ++summary_.fallbacks_by_reason[d.fallback_cause.value_or(control::QpStatus::kNumericalError)];
  }
  if (trace.prediction_failed) ++summary_.prediction_failures;
  if (trace.safety_braked) ++summary_.safety_brakes;
}

void Recorder::NoteTauBar(std::size_t i, const std::optional<int>& age) {
  if (breach_counters_[i] && age && *age > breach_guarantees_[i]) ++*breach_counters_[i];
}

const RunSummary& Recorder::Finish(Network& network, const std::string& failure) {
  summary_.vehicles = metrics_.Finish();
  const std::vector<VehicleMetrics> at_scenario_gap = scenario_gap_metrics_.Finish();
  for (std::size_t i = 0; i < summary_.vehicles.size(); ++i)
    summary_.vehicles[i].cost_scenario_gap = at_scenario_gap[i].cost;
  network.WriteFiles(out_dir_);
  summary_.network = network.Summary();
  summary_.completed = failure.empty();
  summary_.failure = failure;
  summary_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double simulated_s = summary_.steps_done * scenario_.step_length_s;
  summary_.real_time_factor = summary_.wall_s > 0.0 ? simulated_s / summary_.wall_s : kNan;
  WriteSummaryJson(out_dir_ / "summary.json", summary_);
  return summary_;
}

}  // namespace tandem::sim
