#include "sim/platoon/cacc_platoon.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "control/path_cacc.h"
#include "control/ploeg_cacc.h"

namespace tandem::sim {

namespace {

// Plexe's cruise control gain (ccKp, 1/s): a leader back to its target's speed.
constexpr double kLeaderSpeedGain = 1.0;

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
      method_(control::SpecOf(method)),
      mail_(members, InitialBeacons(members, scenario.step_length_s)),
      last_command_(members.size(), 0.0),
      traffic_(scenario, members) {}

CaccPlatoon::Beacon CaccPlatoon::BeaconOf(const Message& message, std::size_t sender,
                                          const std::vector<VehicleObservation>& observed) const {
  return {message.sent_step,
          control::ReadsSpeedOfNow(method_.information) ? observed[sender].speed_mps : message.speed_mps,
          message.plan.front()};
}

CaccPlatoon::Beacon CaccPlatoon::PredecessorBeacon(std::size_t i,
                                                   const std::vector<VehicleObservation>& observed) const {
  const std::size_t pred = *members_[i].predecessor;
  return BeaconOf(mail_.mailbox(i).Newest(), pred, observed);
}

CaccPlatoon::Beacon CaccPlatoon::LeaderBeacon(std::size_t i, const std::vector<VehicleObservation>& observed) const {
  const Member& m = members_[i];
  if (m.predecessor == m.leader) return PredecessorBeacon(i, observed);
  const Beacon direct = BeaconOf(mail_.leader_mailbox(i).Newest(), m.leader, observed);
  // Over the cell the leader's beacon arrives relayed by the predecessor;
  // before any has, the follower holds the common initial knowledge.
  const std::optional<tandem::LeaderBeacon>& relayed = mail_.mailbox(i).Newest().leader;
  if (relayed && relayed->sent_step >= direct.sent_step) {
    return {relayed->sent_step, relayed->speed_mps, relayed->accel_mps2};
  }
  return direct;
}

double CaccPlatoon::FollowerCommand(std::size_t i, const std::vector<VehicleObservation>& observed,
                                    const Beacon& predecessor, const Beacon& leader) const {
  const std::size_t pred = *members_[i].predecessor;
  const double pred_length_m = members_[pred].spec->length_m;
  switch (method_.controller) {
    case control::Controller::kPloeg: {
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
    case control::Controller::kPathCacc: {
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
    case control::Controller::kDmpc: break;
  }
  throw std::logic_error("CaccPlatoon: method " + std::string(method_.name) + " is not a CACC");
}

std::vector<VehicleCommand> CaccPlatoon::Decide(int k, const std::vector<VehicleObservation>& observed,
                                                Network& network) {
  const InputBounds& bounds = scenario_.control.input_bounds;
  std::vector<VehicleCommand> commands(members_.size());
  std::vector<Message> sent(members_.size());
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Member& m = members_[i];
    std::optional<tandem::LeaderBeacon> relayed;
    if (m.is_leader()) {
      // The scenario's reference input, or what traffic allows (docs/method.md 2.8).
      const LeaderTarget target = traffic_.At(k, i, observed[i], {m.reference.InputAt(k)});
      double input = target.inputs.front();
      // Anchored, the feed-forward input alone would leave a leader that
      // traffic stopped standing: a cruise control brings it back to the
      // target's speed, Plexe's CC law u = -k (v - v_des).
      if (target.anchored) input += kLeaderSpeedGain * (target.speed_mps - observed[i].speed_mps);
      commands[i].input_mps2 = std::clamp(input, bounds.min_mps2, bounds.max_mps2);
      commands[i].traffic_capped = target.capped;
      if (target.moved) {
        commands[i].traffic_reference = TrafficReference{target.position_m, target.speed_mps, target.inputs.front()};
      }
      relayed = tandem::LeaderBeacon{k, observed[i].speed_mps, commands[i].input_mps2};
    } else {
      const Beacon predecessor = PredecessorBeacon(i, observed);
      const Beacon leader = LeaderBeacon(i, observed);
      relayed = tandem::LeaderBeacon{leader.sent_step, leader.speed_mps, leader.accel_mps2};
      commands[i].input_mps2 =
          std::clamp(FollowerCommand(i, observed, predecessor, leader), bounds.min_mps2, bounds.max_mps2);
      // A vehicle cut in ahead: its radar's fallback (docs/method.md 2.8).
      if (auto lowered = traffic_.RadarInputs(i, observed, {commands[i].input_mps2})) {
        commands[i].input_mps2 = lowered->front();
      }
      commands[i].info_age_used = k - predecessor.sent_step;
      commands[i].newest_age = commands[i].info_age_used;  // a CACC uses the newest beacon it has
    }
    sent[i] = {k, observed[i].position_m, observed[i].speed_mps, {commands[i].input_mps2}, {0.0}, relayed};
    // A same-step link delivers it before the followers decide (cacc-oracle).
    mail_.Receive(network.Hand(k, i, sent[i]));
  }
  for (std::size_t i = 0; i < members_.size(); ++i) mail_.Sent(i, std::move(sent[i]));
  for (std::size_t i = 0; i < members_.size(); ++i) last_command_[i] = commands[i].input_mps2;
  mail_.ForgetBefore(k + 1);  // a CACC reads only the newest beacon
  return commands;
}

}  // namespace tandem::sim
