#include "sim/dmpc_platoon.h"

#include <algorithm>
#include <stdexcept>

#include "core/vehicle_model.h"
#include "sim/reference_signal.h"

namespace tandem::sim {

std::string DmpcMethodName(DmpcMethod method) {
  switch (method) {
    case DmpcMethod::kPredicted: return "predicted";
    case DmpcMethod::kWorstCase: return "worst-case";
    case DmpcMethod::kZeroDelay: return "zero-delay";
  }
  return "predicted";
}

std::optional<DmpcMethod> ParseDmpcMethod(const std::string& name) {
  for (DmpcMethod m : AllDmpcMethods()) {
    if (DmpcMethodName(m) == name) return m;
  }
  return std::nullopt;
}

std::vector<DmpcMethod> AllDmpcMethods() {
  return {DmpcMethod::kPredicted, DmpcMethod::kWorstCase, DmpcMethod::kZeroDelay};
}

DmpcPlatoon::DmpcPlatoon(const Scenario& scenario, DmpcMethod method, std::vector<network::FlowConfig> flows,
                         const std::string& qp_backend)
    : scenario_(scenario), method_(method), flows_(std::move(flows)), solver_(control::MakeQpSolver(qp_backend)) {
  const ControlConfig& c = scenario.control;
  params_.step_length_s = scenario.step_length_s;
  params_.horizon_steps = c.horizon_steps;
  params_.input_min_mps2 = c.input_bounds.min_mps2;
  params_.input_max_mps2 = c.input_bounds.max_mps2;
  params_.box_position_m = c.relative_state_bounds.position_m;
  params_.box_speed_mps = c.relative_state_bounds.speed_mps;
  params_.weight_position = c.weights.position;
  params_.weight_speed = c.weights.speed;
  params_.weight_input = c.weights.input;
  params_.terminal_scale = c.weights.terminal_scale;
  params_.desired_gap_m = c.desired_gap_m;
  params_.leader_box_mps2 = c.leader_box_mps2;

  const auto h = static_cast<std::size_t>(c.horizon_steps);
  for (const Platoon& platoon : scenario.platoons) {
    for (std::size_t i = 0; i < platoon.vehicles.size(); ++i) {
      const VehicleSpec& v = platoon.vehicles[i];
      Member m;
      m.id = v.id;
      m.length_m = v.length_m;
      m.predecessor = i == 0 ? -1 : static_cast<int>(members_.size()) - 1;
      m.has_follower = i + 1 < platoon.vehicles.size();
      if (i == 0) m.reference = ReferenceOf(scenario, v);
      members_.push_back(m);
      // The common initial knowledge, as a message sent at -1: cruising, no
      // input planned and none allowed (every box 0) until it expires.
      control::Message initial{-1, v.initial_position_m - v.initial_speed_mps * scenario.step_length_s,
                               v.initial_speed_mps, std::vector<double>(h, 0.0), std::vector<double>(h, 0.0)};
      sent_.push_back({{-1, initial}});
    }
  }
  for (std::size_t f = 0; f < flows_.size(); ++f) {
    const std::string& from = scenario.network.flows[f].from;
    const std::string& to = scenario.network.flows[f].to;
    for (std::size_t i = 0; i < members_.size(); ++i) {
      Member& m = members_[i];
      if (m.predecessor >= 0 && m.id == to && members_[static_cast<std::size_t>(m.predecessor)].id == from) {
        m.flow_in = static_cast<int>(f);
        members_[static_cast<std::size_t>(m.predecessor)].flow_out = static_cast<int>(f);
      }
    }
  }
  for (const Member& m : members_) {
    if (m.predecessor >= 0 && m.flow_in < 0) {
      throw std::invalid_argument("vehicle '" + m.id + "': expected a flow from its predecessor in network.flows");
    }
  }
}

const control::Message& DmpcPlatoon::MessageOf(int vehicle, int sent_step) const {
  const auto& messages = sent_[static_cast<std::size_t>(vehicle)];
  // The newest sent at or before sent_step; the initial one (sent at -1)
  // is always there.
  const auto it = messages.upper_bound(std::max(sent_step, -1));
  return std::prev(it)->second;
}

std::vector<VehicleControl> DmpcPlatoon::Step(int k, const std::vector<PlantState>& states,
                                              const std::vector<std::optional<int>>& held,
                                              const network::RpncNetwork* network) {
  const int h = params_.horizon_steps;
  const int tau_bar = scenario_.network.tau_bar_steps;
  std::vector<VehicleControl> controls(members_.size());
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Member& m = members_[i];
    VehicleControl& out = controls[i];
    const control::Message& previous = MessageOf(static_cast<int>(i), k - 1);
    const std::optional<control::Promise> own_previous = previous;
    // Its own message's predicted delay: what stage 2 tightens for.
    int tau_out = 0;
    if (m.flow_out >= 0 && method_ == DmpcMethod::kPredicted) {
      tau_out = tau_bar;
      if (network) {
        const auto& prediction = network->predictions()[static_cast<std::size_t>(m.flow_out)];
        if (prediction.tau_steps) tau_out = *prediction.tau_steps;
      }
    }
    out.tau_out_steps = tau_out;
    if (m.predecessor < 0) {
      control::LeaderInputs in;
      in.k = k;
      in.position_m = states[i].position_m;
      in.speed_mps = states[i].speed_mps;
      const auto kk = static_cast<std::size_t>(k);
      in.reference_position_m = m.reference.states[kk].position_m;
      in.reference_speed_mps = m.reference.states[kk].speed_mps;
      for (int l = 0; l < h; ++l) {
        in.reference_inputs.push_back(
            m.reference.profile ? KnownReferenceInput(*m.reference.profile, m.reference.inputs, k, l) : 0.0);
      }
      in.own_previous = own_previous;
      in.has_follower = m.has_follower;
      in.tau_out_steps = tau_out;
      in.run_stage2 = method_ != DmpcMethod::kWorstCase;
      out.decision = control::SolveLeader(params_, in, *solver_);
    } else {
      const auto f = static_cast<std::size_t>(m.flow_in);
      const bool pinned = flows_[f].fixed_delay_steps.has_value();
      const int worst_age = pinned ? *flows_[f].fixed_delay_steps : tau_bar;
      const int newest = held[f].value_or(-1);
      control::FollowerInputs in;
      in.k = k;
      in.position_m = states[i].position_m;
      in.speed_mps = states[i].speed_mps;
      in.predecessor_length_m = members_[static_cast<std::size_t>(m.predecessor)].length_m;
      in.own_previous = own_previous;
      in.has_follower = m.has_follower;
      in.tau_out_steps = tau_out;
      in.run_stage2 = method_ != DmpcMethod::kWorstCase;
      int used_sent = newest;
      switch (method_) {
        case DmpcMethod::kZeroDelay:
          used_sent = k;  // the predecessor solved first, this step
          in.ages.assign(static_cast<std::size_t>(h), 0);
          break;
        case DmpcMethod::kWorstCase:
          // As through a constant-delay buffer: the information sent tau_wc ago.
          used_sent = std::min(newest, k - worst_age);
          out.prediction_failed = newest < k - worst_age;
          in.ages.assign(static_cast<std::size_t>(h), std::max(worst_age, k - used_sent));
          break;
        case DmpcMethod::kPredicted: {
          in.ages.assign(static_cast<std::size_t>(h), k - newest);
          if (network) {
            const auto& ages = network->predictions()[f].age_steps;
            for (int l = 1; l < h && l < static_cast<int>(ages.size()); ++l) in.ages[static_cast<std::size_t>(l)] = ages[static_cast<std::size_t>(l)];
          }
          break;
        }
      }
      in.predecessor = MessageOf(m.predecessor, used_sent);
      in.ages[0] = k - in.predecessor.sent_step;
      // A realised age above the one it planned with last step: the plan it
      // made then counted on information that has not come (method.md 2.5a).
      if (method_ == DmpcMethod::kPredicted && m.predicted_age_now && in.ages[0] > *m.predicted_age_now) {
        out.prediction_failed = true;
      }
      members_[i].predicted_age_now = h > 1 ? std::optional<int>(in.ages[1]) : std::nullopt;
      out.info_age_used = in.ages[0];
      out.predicted_age_head = h > 1 ? in.ages[1] : in.ages[0];
      out.decision = control::SolveFollower(params_, in, *solver_);
    }
    control::Message message{k, states[i].position_m, states[i].speed_mps, out.decision.plan, out.decision.box};
    // Every message is kept: a receiver may hold an old one for as long as
    // nothing newer reaches it, and must never see a newer one than it holds.
    sent_[i][k] = message;
  }
  return controls;
}

}  // namespace tandem::sim
