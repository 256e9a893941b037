#include "sim/dmpc_platoon.h"

#include "core/errors.h"
#include "sim/reference_signal.h"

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
  params.leader_box_mps2 = c.leader_box_mps2;
  return params;
}

DmpcPlatoon::DmpcPlatoon(const Scenario& scenario, const std::vector<Member>& members, control::Method method,
                         control::QpBackend backend)
    : scenario_(scenario),
      members_(members),
      method_(method),
      params_(DmpcParamsOf(scenario)),
      solver_(control::MakeQpSolver(backend)) {
  for (const Member& m : members) {
    last_sent_.push_back(control::CommonInitialKnowledge(m.spec->initial_position_m, m.spec->initial_speed_mps,
                                                         params_.horizon_steps, scenario.step_length_s));
  }
  for (const Member& m : members) {
    if (m.is_leader()) {
      mailboxes_.emplace_back(last_sent_[static_cast<std::size_t>(m.leader)]);  // unused: a leader hears no one
      policies_.emplace_back();
      continue;
    }
    if (m.flow_in < 0) {
      throw InputError(scenario.source_file.string() + ": vehicle '" + m.spec->id +
                       "': expected a flow from its predecessor in network.flows");
    }
    const FlowSpec& flow = scenario.network.flows[static_cast<std::size_t>(m.flow_in)];
    const int worst_age = flow.fixed_delay_steps.value_or(scenario.network.tau_bar_steps);
    mailboxes_.emplace_back(last_sent_[static_cast<std::size_t>(m.predecessor)]);
    policies_.emplace_back(control::DelayPolicy(method, params_.horizon_steps, worst_age));
  }
  for (const FlowSpec& flow : scenario.network.flows) {
    int sender = -1;
    for (std::size_t i = 0; i < members.size(); ++i) {
      if (members[i].spec->id == flow.from) sender = static_cast<int>(i);
    }
    flow_senders_.push_back(sender);
  }
}

std::vector<VehicleCommand> DmpcPlatoon::Decide(int k, const std::vector<VehicleObservation>& observed,
                                                const std::vector<DelayPrediction>* predictions) {
  std::vector<VehicleCommand> commands(members_.size());
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Member& m = members_[i];
    const DelayPrediction* outgoing =
        predictions && m.flow_out >= 0 ? &(*predictions)[static_cast<std::size_t>(m.flow_out)] : nullptr;
    const int tau_out =
        m.flow_out >= 0 ? control::DelayPolicy::OutgoingDelay(method_, outgoing, scenario_.network.tau_bar_steps) : 0;
    DmpcTrace trace = m.is_leader() ? DecideLeader(k, i, observed[i], tau_out)
                                    : DecideFollower(k, i, observed[i], tau_out, predictions);
    last_sent_[i] = {k, observed[i].position_m, observed[i].speed_mps, trace.decision.plan, trace.decision.box,
                     std::nullopt};
    std::optional<int> age;
    if (!m.is_leader()) age = trace.info_age_used;
    commands[i] = {trace.decision.input_mps2, std::move(trace), age};
  }
  return commands;
}

DmpcTrace DmpcPlatoon::DecideLeader(int k, std::size_t i, const VehicleObservation& observed, int tau_out) {
  const Member& m = members_[i];
  const VehicleState reference = m.reference.StateAt(k);
  control::LeaderInputs in;
  in.k = k;
  in.position_m = observed.position_m;
  in.speed_mps = observed.speed_mps;
  in.reference_position_m = reference.position_m;
  in.reference_speed_mps = reference.speed_mps;
  for (int l = 0; l < params_.horizon_steps; ++l) in.reference_inputs.push_back(m.reference.KnownInputAt(k, l));
  in.own_previous = last_sent_[i];
  in.has_follower = m.has_follower;
  in.tau_out_steps = tau_out;
  in.run_stage2 = control::DelayPolicy::RunsStage2(method_);
  DmpcTrace trace;
  trace.tau_out_steps = tau_out;
  trace.decision = control::SolveLeader(params_, in, *solver_);
  return trace;
}

DmpcTrace DmpcPlatoon::DecideFollower(int k, std::size_t i, const VehicleObservation& observed, int tau_out,
                                      const std::vector<DelayPrediction>* predictions) {
  const Member& m = members_[i];
  const auto pred = static_cast<std::size_t>(m.predecessor);
  // Zero-delay: the predecessor, which decided first, reaches it now.
  if (method_ == control::Method::kZeroDelay) mailboxes_[i].Receive(last_sent_[pred]);
  const DelayPrediction* incoming = predictions ? &(*predictions)[static_cast<std::size_t>(m.flow_in)] : nullptr;
  const control::InformationUsed used = policies_[i]->Choose(k, mailboxes_[i], incoming);
  control::FollowerInputs in;
  in.k = k;
  in.position_m = observed.position_m;
  in.speed_mps = observed.speed_mps;
  in.predecessor = *used.message;
  in.predecessor_length_m = members_[pred].spec->length_m;
  in.ages = used.ages;
  in.own_previous = last_sent_[i];
  in.has_follower = m.has_follower;
  in.tau_out_steps = tau_out;
  in.run_stage2 = control::DelayPolicy::RunsStage2(method_);
  DmpcTrace trace;
  trace.tau_out_steps = tau_out;
  trace.prediction_failed = used.prediction_failed;
  trace.info_age_used = used.ages[0];
  trace.predicted_age_head = used.ages.size() > 1 ? used.ages[1] : used.ages[0];
  trace.decision = control::SolveFollower(params_, in, *solver_);
  return trace;
}

std::vector<Message> DmpcPlatoon::Outbox() const {
  std::vector<Message> outbox;
  for (int sender : flow_senders_) outbox.push_back(sender >= 0 ? last_sent_[static_cast<std::size_t>(sender)] : Message{});
  return outbox;
}

void DmpcPlatoon::Receive(const std::vector<network::Delivery>& deliveries) {
  for (const network::Delivery& delivery : deliveries) {
    for (std::size_t i = 0; i < members_.size(); ++i) {
      if (members_[i].flow_in == delivery.flow) mailboxes_[i].Receive(delivery.payload);
    }
  }
}

}  // namespace tandem::sim
