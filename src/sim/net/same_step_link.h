#pragma once

#include <memory>
#include <vector>

#include "sim/parts/network.h"
#include "sim/parts/platoon_members.h"

namespace tandem::sim {

// An ideal link that no causal network can be (docs/method.md 2.6): a
// member's message reaches its follower, and a leader's every member of its
// platoon, the moment it is handed over, in the same step. zero-delay runs
// it beside the cell, which then carries, schedules and records the
// messages as for the other DMPC methods; cacc-oracle runs it alone.
class SameStepLink : public Network {
 public:
  explicit SameStepLink(const std::vector<Member>& members) : members_(members) {}
  SameStepLink(const std::vector<Member>& members, std::unique_ptr<Network> beside)
      : members_(members), beside_(std::move(beside)) {}

  void Plan(int k, const std::vector<VehicleObservation>& observed) override;
  const std::vector<DelayPrediction>& predictions() const override;
  std::optional<double> plan_ms() const override;
  std::vector<Arrival> Hand(int k, std::size_t sender, const Message& message) override;
  std::vector<Arrival> Send(int k, const std::vector<Message>& sent) override;
  void WriteFiles(const std::filesystem::path& out_dir) override;
  std::optional<nlohmann::ordered_json> Summary() const override;

 private:
  const std::vector<Member>& members_;
  std::unique_ptr<Network> beside_;  // the network that runs beside it, if any
  std::vector<DelayPrediction> none_;
};

}  // namespace tandem::sim
