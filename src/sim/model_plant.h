#pragma once

#include <vector>

#include "core/vehicle_model.h"
#include "scenario/scenario.h"
#include "sim/parts/plant.h"
#include "sim/parts/platoon_members.h"

namespace tandem::sim {

// The exact vehicle model of docs/method.md 2.1 as the plant: this is not
// SUMO. Every vehicle drives along x (y = 0) from its initial state; speeds
// may go negative, as the model allows. A contact is a follower whose
// bumper-to-bumper gap to its predecessor is negative.
class ModelPlant : public Plant {
 public:
  ModelPlant(const Scenario& scenario, const std::vector<Member>& members);

  std::string kind() const override { return "model"; }
  std::string backend() const override { return ""; }
  std::string version() const override { return ""; }
  double state_time_s() const override;
  std::vector<VehicleObservation> Observe() override;
  std::vector<Contact> Contacts() const override;
  PlantEvents TakeEvents() override { return {}; }
  double Command(std::size_t vehicle, double speed_mps, double accel_mps2) override;
  void Advance() override;

 private:
  const std::vector<Member>& members_;
  DoubleIntegrator model_;
  std::vector<VehicleState> states_;
  std::vector<double> commands_;
  std::vector<ActuatorLag> lags_;
};

}  // namespace tandem::sim
