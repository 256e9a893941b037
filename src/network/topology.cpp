#include "network/topology.h"

#include <stdexcept>

namespace tandem::network {

int Topology::AddNode(const std::string& id, NodeKind kind) {
  nodes_.push_back({id, kind});
  out_.emplace_back();
  in_.emplace_back();
  return static_cast<int>(nodes_.size()) - 1;
}

int Topology::AddGroup(const std::string& id, int capacity) {
  if (capacity < 1)
    throw std::invalid_argument("group " + id + " capacity: expected >= 1, got " + std::to_string(capacity));
  groups_.push_back({id, capacity, {}});
  return static_cast<int>(groups_.size()) - 1;
}

int Topology::AddLink(int from, int to, const std::vector<int>& groups, int latency_steps) {
  const int count = static_cast<int>(nodes_.size());
  if (from < 0 || from >= count || to < 0 || to >= count || from == to) {
    throw std::invalid_argument("link: expected two different nodes below " + std::to_string(count) + ", got " +
                                std::to_string(from) + " -> " + std::to_string(to));
  }
  if (latency_steps < 0) throw std::invalid_argument("link latency: expected >= 0 steps");
  const int link = static_cast<int>(links_.size());
  links_.push_back({nodes_[static_cast<std::size_t>(from)].id + "->" + nodes_[static_cast<std::size_t>(to)].id, from,
                    to, groups, latency_steps});
  for (int g : groups) groups_.at(static_cast<std::size_t>(g)).links.push_back(link);
  out_[static_cast<std::size_t>(from)].push_back(link);
  in_[static_cast<std::size_t>(to)].push_back(link);
  return link;
}

int Topology::NodeIndex(const std::string& id) const {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i].id == id) return static_cast<int>(i);
  }
  throw std::invalid_argument("node: expected a known node id, got '" + id + "'");
}

Eigen::MatrixXi Topology::RoutingMatrix() const {
  Eigen::MatrixXi r =
      Eigen::MatrixXi::Zero(static_cast<Eigen::Index>(nodes_.size()), static_cast<Eigen::Index>(links_.size()));
  for (std::size_t j = 0; j < links_.size(); ++j) {
    r(links_[j].from, static_cast<Eigen::Index>(j)) = -1;
    r(links_[j].to, static_cast<Eigen::Index>(j)) = 1;
  }
  return r;
}

Eigen::MatrixXi Topology::ConstituencyMatrix() const {
  Eigen::MatrixXi c =
      Eigen::MatrixXi::Zero(static_cast<Eigen::Index>(groups_.size()), static_cast<Eigen::Index>(links_.size()));
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    for (int j : groups_[g].links) c(static_cast<Eigen::Index>(g), j) = 1;
  }
  return c;
}

Topology BuildCellular(const std::vector<std::string>& vehicle_ids, const std::vector<BaseStationSpec>& base_stations,
                       bool v2v_links) {
  Topology topology;
  std::vector<int> vehicles;
  std::vector<int> sends;
  std::vector<int> receives;
  for (const auto& id : vehicle_ids) {
    vehicles.push_back(topology.AddNode(id, NodeKind::kVehicle));
    sends.push_back(topology.AddGroup(id + ".tx", 1));
    receives.push_back(topology.AddGroup(id + ".rx", 1));
  }
  for (const auto& bs : base_stations) {
    const int node = topology.AddNode(bs.id, NodeKind::kBaseStation);
    const int receiver = topology.AddGroup(bs.id + ".rx", bs.receiver_capacity);
    const int transmitter = topology.AddGroup(bs.id + ".tx", bs.transmitter_capacity);
    for (std::size_t v = 0; v < vehicles.size(); ++v) {
      topology.AddLink(vehicles[v], node, {receiver, sends[v]});
      topology.AddLink(node, vehicles[v], {transmitter, receives[v]});
    }
  }
  if (v2v_links) {
    for (std::size_t a = 0; a < vehicles.size(); ++a) {
      for (std::size_t b = 0; b < vehicles.size(); ++b) {
        if (a != b) topology.AddLink(vehicles[a], vehicles[b], {sends[a], receives[b]});
      }
    }
  }
  return topology;
}

Topology BuildCorridor(const std::vector<std::string>& vehicle_ids, const std::vector<BaseStationSpec>& base_stations,
                       const std::vector<std::vector<int>>& reach, const BackhaulSpec& backhaul) {
  if (reach.size() != vehicle_ids.size()) throw std::invalid_argument("corridor: expected a reach per vehicle");
  if (backhaul.capacity < 1 || backhaul.latency_steps < 1)
    throw std::invalid_argument("backhaul: expected a capacity >= 1 and a latency >= 1 step");
  Topology topology;
  std::vector<int> sends;
  std::vector<int> receives;
  for (const auto& id : vehicle_ids) {
    topology.AddNode(id, NodeKind::kVehicle);
    sends.push_back(topology.AddGroup(id + ".tx", 1));
    receives.push_back(topology.AddGroup(id + ".rx", 1));
  }
  const int first_station = static_cast<int>(vehicle_ids.size());
  std::vector<std::vector<int>> served(base_stations.size());  // station -> vehicles in its reach, in order
  for (std::size_t v = 0; v < reach.size(); ++v) {
    for (int b : reach[v]) served.at(static_cast<std::size_t>(b)).push_back(static_cast<int>(v));
  }
  for (std::size_t b = 0; b < base_stations.size(); ++b) {
    const BaseStationSpec& bs = base_stations[b];
    const int node = topology.AddNode(bs.id, NodeKind::kBaseStation);
    const int receiver = topology.AddGroup(bs.id + ".rx", bs.receiver_capacity);
    const int transmitter = topology.AddGroup(bs.id + ".tx", bs.transmitter_capacity);
    for (int v : served[b]) {
      const auto vi = static_cast<std::size_t>(v);
      topology.AddLink(v, node, {receiver, sends[vi]});
      topology.AddLink(node, v, {transmitter, receives[vi]});
    }
  }
  auto join = [&](std::size_t a, std::size_t b) {
    const int from = first_station + static_cast<int>(a);
    const int to = first_station + static_cast<int>(b);
    const int group = topology.AddGroup(base_stations[a].id + "->" + base_stations[b].id, backhaul.capacity);
    topology.AddLink(from, to, {group}, backhaul.latency_steps);
  };
  for (std::size_t a = 0; a < base_stations.size(); ++a) {
    for (std::size_t b = 0; b < base_stations.size(); ++b) {
      const bool neighbours = a + 1 == b || b + 1 == a;
      if (a != b && (backhaul.all_pairs || neighbours)) join(a, b);
    }
  }
  return topology;
}

}  // namespace tandem::network
