#include "sim/net/rpnc_cell.h"

#include "sim/net/network_outputs.h"

namespace tandem::sim {

RpncCell::RpncCell(const Scenario& scenario, const NetworkSetup& setup, const std::vector<Member>& members,
                   const std::optional<std::filesystem::path>& stream_dir)
    : rpnc_(setup.topology, setup.config, scenario.seed, network::MakeCbcSolver(setup.config.milp)),
      base_stations_(setup.base_station_positions) {
  const std::vector<FlowSpec>& flows = scenario.network.flows;
  for (std::size_t f = 0; f < flows.size(); ++f) {
    std::optional<std::size_t> sender, receiver;
    for (std::size_t i = 0; i < members.size(); ++i) {
      if (members[i].spec->id == flows[f].from) sender = i;
      if (members[i].flow_in == f) receiver = i;
    }
    flow_senders_.push_back(sender);
    flow_receivers_.push_back(receiver);
  }
  if (scenario.network.cells) cells_.emplace(scenario, setup);
  if (stream_dir) files_.emplace(*stream_dir, rpnc_);
}

void RpncCell::Plan(int k, const std::vector<VehicleObservation>& observed) {
  std::vector<network::NodePosition> positions;
  positions.reserve(observed.size() + base_stations_.size());
  for (const VehicleObservation& o : observed) positions.push_back({o.x_m, o.y_m});
  positions.insert(positions.end(), base_stations_.begin(), base_stations_.end());
  rpnc_.Plan(k, positions,
             cells_ ? cells_->Plan(k, observed, last_sent_, rpnc_.topology()) : network::LinkAvailability{});
}

std::optional<double> RpncCell::plan_ms() const { return rpnc_.step_stats().back().plan_ms; }

std::vector<Arrival> RpncCell::Send(int k, const std::vector<Message>& sent) {
  if (cells_) last_sent_ = sent;
  std::vector<Message> outbox;
  if (!sent.empty()) {
    for (const std::optional<std::size_t>& sender : flow_senders_) outbox.push_back(sender ? sent[*sender] : Message{});
  }
  std::vector<Arrival> arrivals;
  std::vector<network::Delivery> deliveries = rpnc_.Send(k, outbox);
  if (files_) files_->Write(rpnc_.Retire(k));
  for (network::Delivery& delivery : deliveries) {
    const std::optional<std::size_t>& receiver = flow_receivers_[static_cast<std::size_t>(delivery.flow)];
    if (!receiver) continue;  // a flow between members that are not neighbours feeds no controller
    arrivals.push_back(
        {*receiver, *flow_senders_[static_cast<std::size_t>(delivery.flow)], std::move(delivery.payload)});
  }
  return arrivals;
}

void RpncCell::WriteFiles(const std::filesystem::path& out_dir) {
  if (!files_) files_.emplace(out_dir, rpnc_);
  files_->Write(rpnc_.RetireAll());
  if (cells_) cells_->WriteFiles(out_dir, rpnc_.topology());
}

std::optional<nlohmann::ordered_json> RpncCell::Summary() const {
  // What was written, and what is left (nothing once WriteFiles ran).
  PacketTotals totals = files_ ? files_->totals() : PacketTotals{};
  for (const network::RetiredPacket& packet : rpnc_.Unretired()) totals.Add(packet);
  nlohmann::ordered_json summary = NetworkSummary(rpnc_, totals);
  if (cells_) summary["cells"] = cells_->Summary();
  return summary;
}

}  // namespace tandem::sim
