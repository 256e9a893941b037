#include "sim/model_plant.h"

#include <limits>

namespace tandem::sim {

ModelPlant::ModelPlant(const Scenario& scenario, const std::vector<Member>& members)
    : members_(members),
      model_(scenario.step_length_s),
      commands_(members.size(), 0.0),
      lags_(members.size(), ActuatorLag(scenario.vehicle.actuator_lag_s, scenario.step_length_s)) {
  for (const Member& m : members) states_.push_back({m.spec->initial_position_m, m.spec->initial_speed_mps});
}

double ModelPlant::state_time_s() const { return std::numeric_limits<double>::quiet_NaN(); }

std::vector<VehicleObservation> ModelPlant::Observe() {
  std::vector<VehicleObservation> observed;
  observed.reserve(states_.size());
  for (std::size_t i = 0; i < states_.size(); ++i) {
    const VehicleState& s = states_[i];
    observed.push_back(
        {s.position_m, s.speed_mps, lags_[i].applied_mps2(), s.position_m, 0.0, 90.0, "model", s.position_m, {}});
  }
  return observed;
}

std::vector<Contact> ModelPlant::Contacts() const {
  std::vector<Contact> contacts;
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Member& m = members_[i];
    if (m.is_leader()) continue;
    const std::size_t pred = *m.predecessor;
    const double gap_m = states_[pred].position_m - members_[pred].spec->length_m - states_[i].position_m;
    if (gap_m < 0.0) contacts.push_back({m.spec->id, members_[pred].spec->id, "model"});
  }
  return contacts;
}

double ModelPlant::Command(std::size_t vehicle, double, double accel_mps2) {
  commands_[vehicle] = lags_[vehicle].Apply(accel_mps2);
  return commands_[vehicle];
}

void ModelPlant::Advance() {
  for (std::size_t i = 0; i < states_.size(); ++i) states_[i] = model_.Step(states_[i], commands_[i]);
}

}  // namespace tandem::sim
