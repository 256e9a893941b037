#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "core/message.h"
#include "sim/parts/plant.h"

namespace tandem::sim {

// A message that reached a platoon member. Arrivals of Send are held from
// the next step on; arrivals of Hand at once (docs/architecture.md).
struct Arrival {
  std::size_t receiver{};  // member index
  std::size_t sender{};    // member index
  Message message;
};

// What the loop and the controllers know of the network their messages
// cross: R-PNC's cell, Plexe's ideal network or the same-step link
// (sim/net). The loop calls Plan, then the controllers decide and may Hand
// their messages over, then Send carries the step's messages.
class Network {
 public:
  virtual ~Network() = default;
  // The first half of step k: plans with the vehicles' positions now, in
  // member order, and publishes the predictions.
  virtual void Plan(int k, const std::vector<VehicleObservation>& observed) = 0;
  // What the last Plan published, one per flow of the scenario; empty for a
  // network that predicts nothing.
  virtual const std::vector<DelayPrediction>& predictions() const = 0;
  // How long the last Plan took, for rpnc_timing.csv; nothing where no
  // scheduler runs.
  virtual std::optional<double> plan_ms() const = 0;
  // A member's message of step k, handed over the moment it decided (in
  // platoon order): what reaches its receivers within the same step. Only a
  // same-step link delivers anything here.
  virtual std::vector<Arrival> Hand(int k, std::size_t sender, const Message& message) = 0;
  // The second half of step k: carries each member's message of step k
  // (`sent`, in member order; empty: empty messages) and returns what
  // arrived by the end of the step.
  virtual std::vector<Arrival> Send(int k, const std::vector<Message>& sent) = 0;
  // The network's own files (packets.csv, hops.csv) into out_dir, and its
  // block of summary.json; neither for a network that keeps no record.
  // WriteFiles ends the network's records: what it has not written yet as
  // the run went is written now.
  virtual void WriteFiles(const std::filesystem::path& out_dir) = 0;
  virtual std::optional<nlohmann::ordered_json> Summary() const = 0;
};

}  // namespace tandem::sim
