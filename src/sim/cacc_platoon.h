#pragma once

#include <vector>

#include "scenario/scenario.h"
#include "sim/controllers.h"
#include "sim/platoon_members.h"

namespace tandem::sim {

// The cacc method: the leader applies its reference; each follower applies
// the PATH CACC with its predecessor's and leader's inputs of this same
// step, as over an ideal network (zero delay, no loss). It sends nothing
// over the scenario's network.
class CaccPlatoon : public Controllers {
 public:
  CaccPlatoon(const Scenario& scenario, const std::vector<Member>& members);
  std::vector<VehicleCommand> Decide(int k, const std::vector<VehicleObservation>& observed,
                                     const std::vector<DelayPrediction>* predictions) override;
  std::vector<Message> Outbox() const override { return {}; }
  void Receive(const std::vector<network::Delivery>&) override {}

 private:
  const Scenario& scenario_;
  const std::vector<Member>& members_;
};

// `tandem network`: nobody controls anything. Every vehicle keeps its
// initial speed, and the network carries empty messages.
class Cruise : public Controllers {
 public:
  explicit Cruise(std::size_t vehicles) : vehicles_(vehicles) {}
  std::vector<VehicleCommand> Decide(int, const std::vector<VehicleObservation>&,
                                     const std::vector<DelayPrediction>*) override {
    return std::vector<VehicleCommand>(vehicles_);
  }
  std::vector<Message> Outbox() const override { return {}; }
  void Receive(const std::vector<network::Delivery>&) override {}

 private:
  std::size_t vehicles_;
};

}  // namespace tandem::sim
