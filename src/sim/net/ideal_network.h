#pragma once

#include <vector>

#include "sim/parts/network.h"
#include "sim/parts/platoon_members.h"

namespace tandem::sim {

// Plexe's ideal network (docs/method.md 2.6): every member's message of
// step k reaches its follower and, where the leader is not the
// predecessor, the leader's reaches every member of its platoon, at the end
// of the step, never lost. It predicts nothing and keeps no record.
class IdealNetwork : public Network {
 public:
  explicit IdealNetwork(const std::vector<Member>& members) : members_(members) {}

  void Plan(int, const std::vector<VehicleObservation>&) override {}
  const std::vector<DelayPrediction>& predictions() const override { return none_; }
  std::optional<double> plan_ms() const override { return std::nullopt; }
  std::vector<Arrival> Hand(int, std::size_t, const Message&) override { return {}; }
  std::vector<Arrival> Send(int k, const std::vector<Message>& sent) override;
  void WriteFiles(const std::filesystem::path&) override {}
  std::optional<nlohmann::ordered_json> Summary() const override { return std::nullopt; }

 private:
  const std::vector<Member>& members_;
  std::vector<DelayPrediction> none_;
};

// The arrivals of `message` from `sender` at an ideal link: at its follower,
// and, for a leader, at every member of its platoon.
std::vector<Arrival> IdealArrivals(const std::vector<Member>& members, std::size_t sender, const Message& message);

}  // namespace tandem::sim
