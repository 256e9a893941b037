#include "sim/platoon/dmpc_platoon.h"

#include "control/safety_brake.h"
#include "core/errors.h"
#include "sim/parts/reference_signal.h"

namespace tandem::sim {

control::DmpcParams DmpcParamsOf(const Scenario& scenario) {
  const ControlConfig& c = scenario.control;
  control::DmpcParams params;
  params.step_length_s = scenario.step_length_s;
  params.horizon_steps = c.horizon_steps;
  params.input_min_mps2 = c.input_bounds.min_mps2;
  params.input_max_mps2 = c.input_bounds.max_mps2;
  params.box_position_m = c.relative_state_bounds.position_m;
  params.box_speed_mps = c.relative_state_bounds.speed_mps;
  params.weight_position = c.weights.position;
  params.weight_speed = c.weights.speed;
  params.weight_input = c.weights.input;
  params.terminal_scale = c.weights.terminal_scale;
  params.desired_gap_m = c.desired_gap_m;
  params.time_headway_s = c.time_headway_s;
  params.leader_box_mps2 = c.leader_box_mps2;
  params.disturbance_feedback = c.disturbance_feedback;
  return params;
}

namespace {

control::CodesignCommitment CodesignCommitmentOf(const Scenario& scenario) {
  switch (scenario.control.codesign.commitment) {
    case CodesignConfig::Commitment::kLikely: return control::CodesignCommitment::kLikely;
    case CodesignConfig::Commitment::kReliable: return control::CodesignCommitment::kReliable;
    case CodesignConfig::Commitment::kNone: return control::CodesignCommitment::kNone;
  }
  return control::CodesignCommitment::kLikely;
}

// A switch every DMPC method takes from its scenario-wide key (`asked`) and
// that codesign also turns on from its own key under control.codesign
// (docs/method.md 2.6a): the held plan, the measured predecessor.
bool AskedOrCodesigns(const control::MethodSpec& method, bool asked, bool codesign_own) {
  switch (method.commitment) {
    case control::Commitment::kNone:
    case control::Commitment::kReliable: return asked;
    case control::Commitment::kCodesign: return asked || codesign_own;
  }
  return asked;
}

// The safety brake the method's followers check their plan with before
// they apply it (docs/method.md 2.6b): control.safety_brake where it is not
// off; otherwise codesign's own (control.codesign.safety_brake), and none
// for the other methods.
SafetyBrake SafetyBrakeFor(const control::MethodSpec& method, const Scenario& scenario) {
  const SafetyBrake asked = scenario.control.safety_brake;
  if (asked != SafetyBrake::kOff || method.commitment != control::Commitment::kCodesign) return asked;
  return scenario.control.codesign.safety_brake;
}

// What the network published for `flow`, if it published anything.
const DelayPrediction* PredictionOf(const std::vector<DelayPrediction>& predictions,
                                    const std::optional<std::size_t>& flow) {
  return flow && *flow < predictions.size() ? &predictions[*flow] : nullptr;
}

std::vector<Message> InitialKnowledge(const std::vector<Member>& members, int horizon_steps, double step_length_s) {
  std::vector<Message> initial;
  for (const Member& m : members) {
    initial.push_back(control::CommonInitialKnowledge(m.spec->initial_position_m, m.spec->initial_speed_mps,
                                                      horizon_steps, step_length_s));
  }
  return initial;
}

}  // namespace

DmpcPlatoon::DmpcPlatoon(const Scenario& scenario, const std::vector<Member>& members, control::Method method,
                         control::QpBackend backend)
    : DmpcPlatoon(scenario, members, method, control::MakeQpSolver(backend)) {}

DmpcPlatoon::DmpcPlatoon(const Scenario& scenario, const std::vector<Member>& members, control::Method method,
                         std::unique_ptr<control::QpSolver> solver)
    : scenario_(scenario),
      members_(members),
      method_(control::SpecOf(method)),
      codesign_commitment_(CodesignCommitmentOf(scenario)),
      params_(DmpcParamsOf(scenario)),
      solver_(std::move(solver)),
      mail_(members, InitialKnowledge(members, params_.horizon_steps, scenario.step_length_s)),
      traffic_(scenario, members) {
  params_.hold_beyond_horizon = AskedOrCodesigns(method_, scenario.control.beyond_horizon == BeyondHorizon::kHold,
                                                 scenario.control.codesign.hold_beyond_horizon);
  safety_brake_ = SafetyBrakeFor(method_, scenario);
  measures_predecessor_ = AskedOrCodesigns(method_, scenario.control.predecessor_state == PredecessorState::kMeasured,
                                           scenario.control.codesign.measure_predecessor);
  for (const Member& m : members) {
    if (m.is_leader()) {
      policies_.emplace_back();
      continue;
    }
    if (!m.flow_in) {
      throw InputError(scenario.source_file.string() + ": vehicle '" + m.spec->id +
                       "': expected a flow from its predecessor in network.flows");
    }
    const FlowSpec& flow = scenario.network.flows[*m.flow_in];
    const int worst_age = flow.fixed_delay_steps.value_or(scenario.network.tau_bar_steps);
    policies_.emplace_back(control::DelayPolicy(method_.information, params_.horizon_steps, worst_age));
    longest_look_back_ = std::max(longest_look_back_, worst_age);
  }
}

int DmpcPlatoon::SetThreads(int threads) {
  pool_.reset();
  if (threads > 1 && solver_->thread_safe() && !control::DecidesInTurn(method_.information) && members_.size() > 1) {
    pool_ = std::make_unique<ThreadPool>(threads);
  }
  return pool_ ? pool_->threads() : 1;
}

DmpcTrace DmpcPlatoon::DecideOne(int k, std::size_t i, const std::vector<VehicleObservation>& observed,
                                 const std::vector<DelayPrediction>& predictions) {
  const Member& m = members_[i];
  const int tau_out = m.flow_out ? control::DelayPolicy::OutgoingDelay(method_.commitment, codesign_commitment_,
                                                                       PredictionOf(predictions, m.flow_out),
                                                                       scenario_.network.tau_bar_steps)
                                 : 0;
  return m.is_leader() ? DecideLeader(k, i, observed[i], tau_out)
                       : DecideFollower(k, i, observed, tau_out, predictions);
}

std::vector<VehicleCommand> DmpcPlatoon::Decide(int k, const std::vector<VehicleObservation>& observed,
                                                Network& network) {
  const std::vector<DelayPrediction>& predictions = network.predictions();
  std::vector<VehicleCommand> commands(members_.size());
  // In parallel, each vehicle reads only its own mailbox and last message
  // and writes only its own slot; they are published after all decided,
  // in platoon order, as in turn.
  std::vector<DmpcTrace> traces(members_.size());
  if (pool_) {
    pool_->ParallelFor(members_.size(), [&](std::size_t i) { traces[i] = DecideOne(k, i, observed, predictions); });
  }
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Member& m = members_[i];
    if (!pool_) traces[i] = DecideOne(k, i, observed, predictions);
    DmpcTrace& trace = traces[i];
    // A vehicle cut in ahead of a follower: its radar's fallback, and the
    // plan it sends says so (docs/method.md 2.8).
    std::optional<std::vector<double>> lowered;
    if (!m.is_leader()) lowered = traffic_.RadarInputs(i, observed, trace.decision.plan);
    if (lowered) {
      trace.decision.plan = std::move(*lowered);
      trace.decision.input_mps2 = trace.decision.plan.front();
    }
    if (!m.is_leader() && safety_brake_ != SafetyBrake::kOff) {
      if (const std::optional<double> braked = SafetyBrakeOf(k, i, observed, trace.decision.input_mps2)) {
        trace.decision.plan.front() = *braked;
        trace.decision.input_mps2 = *braked;
        trace.safety_braked = true;
      }
    }
    mail_.Sent(
        i, {k, observed[i].position_m, observed[i].speed_mps, trace.decision.plan, trace.decision.box, std::nullopt});
    // A same-step link delivers it before the follower decides (zero-delay).
    mail_.Receive(network.Hand(k, i, mail_.last_sent(i)));
    std::optional<int> age, newest;
    if (!m.is_leader()) {
      age = trace.info_age_used;
      newest = trace.newest_age;
    }
    const bool capped = trace.traffic_capped;
    const std::optional<TrafficReference> moved = trace.traffic_reference;
    commands[i] = {trace.decision.input_mps2, std::move(trace), age, newest, capped, moved};
  }
  // From k + 1 on a policy asks for nothing sent before k + 1 - its worst
  // age (control/delay_policy.cpp).
  mail_.ForgetBefore(k + 1 - longest_look_back_);
  return commands;
}

std::optional<double> DmpcPlatoon::SafetyBrakeOf(int k, std::size_t i, const std::vector<VehicleObservation>& observed,
                                                 double planned_mps2) const {
  const std::size_t pred = *members_[i].predecessor;
  const VehicleObservation& ahead = observed[pred];
  control::SafetyView view;
  view.gap_m = ahead.position_m - members_[pred].spec->length_m - observed[i].position_m;
  view.own_speed_mps = observed[i].speed_mps;
  view.predecessor_speed_mps = ahead.speed_mps;
  view.predecessor_lowest_mps2 = control::PredecessorLowestInputs(
      mail_.mailbox(i).Newest(), k, ahead.accel_mps2, params_.input_min_mps2, safety_brake_ == SafetyBrake::kSound);
  control::SafetyBrakeParams brake;
  brake.step_s = params_.step_length_s;
  brake.input_min_mps2 = params_.input_min_mps2;
  return control::SafetyBrake(view, planned_mps2, brake);
}

control::OwnInputs DmpcPlatoon::OwnOf(int k, std::size_t i, const VehicleObservation& observed, int tau_out) const {
  control::OwnInputs own;
  own.k = k;
  own.position_m = observed.position_m;
  own.speed_mps = observed.speed_mps;
  own.own_previous = mail_.last_sent(i);
  own.has_follower = members_[i].has_follower;
  // Nothing is delayed under zero-delay: a follower never holds an old
  // promise, so none needs nesting (docs/method.md 2.6).
  own.nest_promises = control::NestsPromises(method_.information);
  own.tau_out_steps = tau_out;
  own.run_stage2 = method_.runs_stage2;
  return own;
}

DmpcTrace DmpcPlatoon::DecideLeader(int k, std::size_t i, const VehicleObservation& observed, int tau_out) {
  // The scenario's reference, or where traffic holds the leader back, the
  // one traffic allows (docs/method.md 2.8).
  std::vector<double> known;
  for (int l = 0; l < params_.horizon_steps; ++l) known.push_back(members_[i].reference.KnownInputAt(k, l));
  LeaderTarget target = traffic_.At(k, i, observed, std::move(known));
  std::optional<TrafficReference> moved;
  if (target.moved) moved = TrafficReference{target.position_m, target.speed_mps, target.inputs.front()};
  control::LeaderInputs in;
  static_cast<control::OwnInputs&>(in) = OwnOf(k, i, observed, tau_out);
  in.reference_position_m = target.position_m;
  in.reference_speed_mps = target.speed_mps;
  in.reference_inputs = std::move(target.inputs);
  in.max_speed_mps = target.max_speed_mps;
  DmpcTrace trace;
  trace.tau_out_steps = tau_out;
  trace.decision = control::SolveLeader(params_, in, *solver_);
  trace.traffic_capped = target.capped;
  trace.traffic_reference = moved;
  return trace;
}

DmpcTrace DmpcPlatoon::DecideFollower(int k, std::size_t i, const std::vector<VehicleObservation>& observed,
                                      int tau_out, const std::vector<DelayPrediction>& predictions) {
  const Member& m = members_[i];
  const std::size_t pred = *m.predecessor;
  const control::InformationUsed used = policies_[i]->Choose(k, mail_.mailbox(i), PredictionOf(predictions, m.flow_in));
  control::FollowerInputs in;
  static_cast<control::OwnInputs&>(in) = OwnOf(k, i, observed[i], tau_out);
  in.predecessor = *used.message;
  in.predecessor_length_m = members_[pred].spec->length_m;
  in.ages = used.ages;
  if (measures_predecessor_) {
    const VehicleObservation& seen = observed[pred];
    in.predecessor = control::RebasedOnMeasurement(params_, in.predecessor, k,
                                                   {seen.position_m, seen.speed_mps, seen.accel_mps2}, in.ages);
  }
  DmpcTrace trace;
  trace.tau_out_steps = tau_out;
  trace.prediction_failed = used.prediction_failed;
  trace.info_age_used = used.ages[0];
  trace.newest_age = used.newest_age;
  trace.predicted_age_head = used.ages.size() > 1 ? used.ages[1] : used.ages[0];
  trace.decision = control::SolveFollower(params_, in, *solver_);
  return trace;
}

}  // namespace tandem::sim
