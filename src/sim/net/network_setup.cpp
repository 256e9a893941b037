#include "sim/net/network_setup.h"

#include "core/errors.h"
#include "scenario/scenario_loader.h"
#include "sim/net/cell_reach.h"

namespace tandem::sim {

NetworkSetup BuildNetworkSetup(const Scenario& scenario) {
  const NetworkConfig& net = scenario.network;
  NetworkSetup setup;
  setup.vehicle_ids = VehicleIds(scenario);
  std::vector<network::BaseStationSpec> stations;
  for (const BaseStation& bs : net.base_stations) {
    stations.push_back({bs.id, bs.receiver_capacity, bs.transmitter_capacity});
    setup.base_station_positions.push_back({bs.x_m, bs.y_m});
  }
  const bool scheduled_flows =
      std::any_of(net.flows.begin(), net.flows.end(), [](const FlowSpec& f) { return !f.fixed_delay_steps; });
  if (scheduled_flows && stations.empty() && !net.v2v_links) {
    throw InputError(scenario.source_file.string() +
                     ": field 'network.base_stations' is empty and 'network.v2v_links' is false; expected a base "
                     "station or direct links, so that scheduled flows can move");
  }
  if (net.cells) {
    setup.reach = CellReach(scenario, setup.base_station_positions);
    const BackhaulConfig& b = net.backhaul;
    setup.topology =
        network::BuildCorridor(setup.vehicle_ids, stations, setup.reach, {b.capacity, b.latency_steps, b.all_pairs});
    // Many small per-flow blocks, and contention within a cell, not across
    // the corridor (docs/method.md 1.7, docs/benchmarks.md "Corridor").
    setup.config.merge_contended_flows = true;
    setup.config.milp.presolve = false;
  } else {
    setup.topology = network::BuildCellular(setup.vehicle_ids, stations, net.v2v_links);
  }

  network::RpncConfig& config = setup.config;
  config.phi = net.phi;
  config.reliability_split = net.reliability_split == ReliabilitySplit::kPath ? network::ReliabilitySplit::kPath
                                                                              : network::ReliabilitySplit::kPerHop;
  config.horizon_steps = net.horizon_steps;
  config.tau_bar_steps = net.tau_bar_steps;
  const ChannelConfig& ch = net.channel;
  config.chain = ch.kind == ChannelKind::kIid
                     ? network::IndependentChannel(ch.p_success_good)
                     : network::GilbertElliott(ch.p_success_good, ch.p_success_bad, ch.p_good_to_bad, ch.p_bad_to_good);
  config.path_loss = {ch.path_loss.enabled, ch.path_loss.midpoint_m, ch.path_loss.width_m};
  for (const FlowSpec& flow : net.flows) {
    config.flows.push_back({flow.from + "->" + flow.to, setup.topology.NodeIndex(flow.from),
                            setup.topology.NodeIndex(flow.to), flow.period_steps, flow.fixed_delay_steps});
  }
  for (const ForcedDelay& forced : net.forced_delays) {
    for (std::size_t f = 0; f < net.flows.size(); ++f) {
      if (net.flows[f].from == forced.from && net.flows[f].to == forced.to) {
        config.forced_delays.push_back({static_cast<int>(f), forced.sent_step, forced.delay_steps});
      }
    }
  }
  return setup;
}

}  // namespace tandem::sim
