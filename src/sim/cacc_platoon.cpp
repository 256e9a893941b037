#include "sim/cacc_platoon.h"

#include <algorithm>

#include "control/path_cacc.h"

namespace tandem::sim {

CaccPlatoon::CaccPlatoon(const Scenario& scenario, const std::vector<Member>& members)
    : scenario_(scenario), members_(members) {}

std::vector<VehicleCommand> CaccPlatoon::Decide(int k, const std::vector<VehicleObservation>& observed,
                                                const std::vector<DelayPrediction>*) {
  const control::PathCaccGains gains{scenario_.cacc.c1, scenario_.cacc.xi, scenario_.cacc.omega_n_radps};
  const InputBounds& bounds = scenario_.control.input_bounds;
  std::vector<VehicleCommand> commands(members_.size());
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Member& m = members_[i];
    double u = 0.0;
    if (m.is_leader()) {
      u = m.reference.InputAt(k);
    } else {
      const auto pred = static_cast<std::size_t>(m.predecessor);
      const auto lead = static_cast<std::size_t>(m.leader);
      control::PathCaccInputs in;
      in.position_m = observed[i].position_m;
      in.speed_mps = observed[i].speed_mps;
      in.predecessor_position_m = observed[pred].position_m;
      in.predecessor_length_m = members_[pred].spec->length_m;
      in.predecessor_speed_mps = observed[pred].speed_mps;
      in.predecessor_accel_mps2 = commands[pred].input_mps2;
      in.leader_speed_mps = observed[lead].speed_mps;
      in.leader_accel_mps2 = commands[lead].input_mps2;
      u = control::PathCaccAcceleration(gains, in, scenario_.control.desired_gap_m);
    }
    commands[i].input_mps2 = std::clamp(u, bounds.min_mps2, bounds.max_mps2);
  }
  return commands;
}

}  // namespace tandem::sim
