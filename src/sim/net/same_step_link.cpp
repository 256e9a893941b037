#include "sim/net/same_step_link.h"

#include "sim/net/ideal_network.h"

namespace tandem::sim {

void SameStepLink::Plan(int k, const std::vector<VehicleObservation>& observed) {
  if (beside_) beside_->Plan(k, observed);
}

const std::vector<DelayPrediction>& SameStepLink::predictions() const {
  return beside_ ? beside_->predictions() : none_;
}

std::optional<double> SameStepLink::plan_ms() const { return beside_ ? beside_->plan_ms() : std::nullopt; }

std::vector<Arrival> SameStepLink::Hand(int, std::size_t sender, const Message& message) {
  return IdealArrivals(members_, sender, message);
}

std::vector<Arrival> SameStepLink::Send(int k, const std::vector<Message>& sent) {
  return beside_ ? beside_->Send(k, sent) : std::vector<Arrival>{};
}

void SameStepLink::WriteFiles(const std::filesystem::path& out_dir) {
  if (beside_) beside_->WriteFiles(out_dir);
}

std::optional<nlohmann::ordered_json> SameStepLink::Summary() const {
  return beside_ ? beside_->Summary() : std::nullopt;
}

}  // namespace tandem::sim
