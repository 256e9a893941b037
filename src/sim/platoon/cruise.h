#pragma once

#include <vector>

#include "sim/parts/controllers.h"

namespace tandem::sim {

// `tandem network`: nobody controls anything. Every vehicle keeps its
// initial speed, and the network carries empty messages.
class Cruise : public Controllers {
 public:
  explicit Cruise(std::size_t vehicles) : vehicles_(vehicles) {}
  std::vector<VehicleCommand> Decide(int, const std::vector<VehicleObservation>&, Network&) override {
    return std::vector<VehicleCommand>(vehicles_);
  }
  std::vector<Message> Sent() const override { return {}; }
  void Receive(const std::vector<Arrival>&) override {}

 private:
  std::size_t vehicles_;
};

}  // namespace tandem::sim
