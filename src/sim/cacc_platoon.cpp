#include "sim/cacc_platoon.h"

#include <algorithm>

#include "control/path_cacc.h"
#include "control/ploeg_cacc.h"

namespace tandem::sim {

namespace {

// One entry of plan and box: a beacon carries the acceleration now.
std::vector<Message> InitialBeacons(const std::vector<Member>& members, double step_length_s) {
  std::vector<Message> initial;
  for (const Member& m : members) {
    initial.push_back(
        control::CommonInitialKnowledge(m.spec->initial_position_m, m.spec->initial_speed_mps, 1, step_length_s));
  }
  return initial;
}

}  // namespace

CaccPlatoon::CaccPlatoon(const Scenario& scenario, const std::vector<Member>& members, control::Method method)
    : scenario_(scenario),
      members_(members),
      method_(method),
      ploeg_(method == control::Method::kPloeg || method == control::Method::kPloegIdeal),
      mail_(scenario, members, InitialBeacons(members, scenario.step_length_s)),
      last_command_(members.size(), 0.0) {}

CaccPlatoon::Beacon CaccPlatoon::PredecessorBeacon(int k, std::size_t i, const std::vector<VehicleCommand>& commands,
                                                   const std::vector<VehicleObservation>& observed) const {
  const auto pred = static_cast<std::size_t>(members_[i].predecessor);
  switch (method_) {
    case control::Method::kCaccOracle: return {k, observed[pred].speed_mps, commands[pred].input_mps2};
    case control::Method::kCaccIdeal:
    case control::Method::kPloegIdeal:
      // Plexe's ideal network, as its CC model's auto-feeding reads it: the
      // speed of now, the acceleration applied over the last step.
      return {mail_.last_sent(pred).sent_step, observed[pred].speed_mps, mail_.last_sent(pred).plan.front()};
    default: {
      const Message& m = mail_.mailbox(i).Newest();
      return {m.sent_step, m.speed_mps, m.plan.front()};
    }
  }
}

CaccPlatoon::Beacon CaccPlatoon::LeaderBeacon(int k, std::size_t i, const std::vector<VehicleCommand>& commands,
                                              const std::vector<VehicleObservation>& observed) const {
  const Member& m = members_[i];
  const auto lead = static_cast<std::size_t>(m.leader);
  switch (method_) {
    case control::Method::kCaccOracle: return {k, observed[lead].speed_mps, commands[lead].input_mps2};
    case control::Method::kCacc:
    case control::Method::kPloeg: {
      if (m.predecessor == m.leader) return PredecessorBeacon(k, i, commands, observed);
      // Over the network the leader's beacon arrives relayed by the predecessor;
      // before any has, the follower holds the common initial knowledge.
      const Message& newest = mail_.mailbox(i).Newest();
      if (newest.leader) return {newest.leader->sent_step, newest.leader->speed_mps, newest.leader->accel_mps2};
      return {kInitialKnowledgeSentStep, members_[lead].spec->initial_speed_mps, 0.0};
    }
    default:  // ideal, as for the predecessor
      return {mail_.last_sent(lead).sent_step, observed[lead].speed_mps, mail_.last_sent(lead).plan.front()};
  }
}

double CaccPlatoon::FollowerCommand(std::size_t i, const std::vector<VehicleObservation>& observed,
                                    const Beacon& predecessor, const Beacon& leader) const {
  const Member& m = members_[i];
  const auto pred = static_cast<std::size_t>(m.predecessor);
  const double pred_length_m = members_[pred].spec->length_m;
  if (ploeg_) {
    const PloegConfig& p = scenario_.ploeg;
    const control::PloegGains gains{p.headway_s, p.kp, p.kd, p.standstill_m};
    control::PloegInputs in;
    in.gap_m = observed[pred].position_m - pred_length_m - observed[i].position_m;
    in.speed_mps = observed[i].speed_mps;
    in.accel_mps2 = observed[i].accel_mps2;
    in.predecessor_speed_mps = observed[pred].speed_mps;
    in.predecessor_accel_mps2 = predecessor.accel_mps2;
    in.previous_command_mps2 = last_command_[i];
    return control::PloegCommand(gains, in, scenario_.step_length_s);
  }
  const control::PathCaccGains gains{scenario_.cacc.c1, scenario_.cacc.xi, scenario_.cacc.omega_n_radps};
  control::PathCaccInputs in;
  in.position_m = observed[i].position_m;
  in.speed_mps = observed[i].speed_mps;
  in.predecessor_position_m = observed[pred].position_m;
  in.predecessor_length_m = pred_length_m;
  in.predecessor_speed_mps = predecessor.speed_mps;
  in.predecessor_accel_mps2 = predecessor.accel_mps2;
  in.leader_speed_mps = leader.speed_mps;
  in.leader_accel_mps2 = leader.accel_mps2;
  return control::PathCaccAcceleration(gains, in, scenario_.control.desired_gap_m);
}

std::vector<VehicleCommand> CaccPlatoon::Decide(int k, const std::vector<VehicleObservation>& observed,
                                                const std::vector<DelayPrediction>*) {
  const InputBounds& bounds = scenario_.control.input_bounds;
  std::vector<VehicleCommand> commands(members_.size());
  std::vector<Message> sent(members_.size());
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Member& m = members_[i];
    std::optional<tandem::LeaderBeacon> relayed;
    if (m.is_leader()) {
      commands[i].input_mps2 = std::clamp(m.reference.InputAt(k), bounds.min_mps2, bounds.max_mps2);
    } else {
      const Beacon predecessor = PredecessorBeacon(k, i, commands, observed);
      const Beacon leader = LeaderBeacon(k, i, commands, observed);
      relayed = tandem::LeaderBeacon{leader.sent_step, leader.speed_mps, leader.accel_mps2};
      commands[i].input_mps2 =
          std::clamp(FollowerCommand(i, observed, predecessor, leader), bounds.min_mps2, bounds.max_mps2);
      commands[i].info_age_used = k - predecessor.sent_step;
      commands[i].newest_age = commands[i].info_age_used;  // a CACC uses the newest beacon it has
    }
    if (m.is_leader()) relayed = tandem::LeaderBeacon{k, observed[i].speed_mps, commands[i].input_mps2};
    sent[i] = {k, observed[i].position_m, observed[i].speed_mps, {commands[i].input_mps2}, {0.0}, relayed};
  }
  // The beacons of step k are what the ideal network delivers for k + 1.
  for (std::size_t i = 0; i < members_.size(); ++i) mail_.Sent(i, std::move(sent[i]));
  for (std::size_t i = 0; i < members_.size(); ++i) last_command_[i] = commands[i].input_mps2;
  return commands;
}

std::vector<Message> CaccPlatoon::Outbox() const {
  return control::UsesNetwork(method_) ? mail_.Outbox() : std::vector<Message>{};
}

void CaccPlatoon::Receive(const std::vector<network::Delivery>& deliveries) { mail_.Receive(deliveries); }

}  // namespace tandem::sim
