#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "network/rpnc.h"
#include "sim/net/cell_attachments.h"
#include "sim/net/network_outputs.h"
#include "sim/net/network_setup.h"
#include "sim/parts/network.h"
#include "sim/parts/platoon_members.h"

namespace tandem::sim {

// The scenario's cell under R-PNC (docs/method.md 1): a flow's packets carry
// its sender's message, scheduled, lost and delivered as R-PNC decides. A
// delivery reaches the member whose predecessor sends the flow. Under
// network.cells, a corridor of them: each vehicle's radio links go to its
// serving cell only, over the topology ahead (docs/method.md 1.7).
class RpncCell : public Network {
 public:
  // With stream_dir, packets.csv and hops.csv are written there as the run
  // goes, and R-PNC forgets each record once written (memory flat with the
  // run's length); without, at WriteFiles.
  RpncCell(const Scenario& scenario, const NetworkSetup& setup, const std::vector<Member>& members,
           const std::optional<std::filesystem::path>& stream_dir = std::nullopt);

  void Plan(int k, const std::vector<VehicleObservation>& observed) override;
  const std::vector<DelayPrediction>& predictions() const override { return rpnc_.predictions(); }
  std::optional<double> plan_ms() const override;
  std::vector<Arrival> Hand(int, std::size_t, const Message&) override { return {}; }
  std::vector<Arrival> Send(int k, const std::vector<Message>& sent) override;
  void WriteFiles(const std::filesystem::path& out_dir) override;
  std::optional<nlohmann::ordered_json> Summary() const override;

  const network::RpncNetwork& rpnc() const { return rpnc_; }
  const std::optional<CellAttachments>& cells() const { return cells_; }

 private:
  network::RpncNetwork rpnc_;
  std::vector<network::NodePosition> base_stations_;        // the nodes after the vehicles
  std::vector<std::optional<std::size_t>> flow_senders_;    // per flow: the member that sends it
  std::vector<std::optional<std::size_t>> flow_receivers_;  // per flow: the member it feeds (flow_in)
  std::optional<CellAttachments> cells_;
  std::optional<NetworkFiles> files_;
  std::vector<Message> last_sent_;  // each member's message of the last step, for the topology ahead
};

}  // namespace tandem::sim
