#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace tandem::network {

enum class NodeKind { kVehicle, kBaseStation };

struct Node {
  std::string id;
  NodeKind kind{NodeKind::kVehicle};
};

// A directed link a -> b (docs/method.md 1.1).
struct Link {
  std::string id;
  int from{};
  int to{};
  std::vector<int> groups;  // the conflict groups it occupies
  // 0: a radio link, its attempts as lucky as its channel. A wired link (a
  // backhaul between base stations) always delivers, this many steps after
  // its hop starts (docs/method.md 1.7).
  int latency_steps{0};
  bool wired() const { return latency_steps > 0; }
};

// A set of links that share one resource; at most `capacity` of them may be
// active at a step.
struct ConflictGroup {
  std::string id;
  int capacity{1};
  std::vector<int> links;
};

class Topology {
 public:
  int AddNode(const std::string& id, NodeKind kind);
  int AddGroup(const std::string& id, int capacity);
  // Adds link from -> to, occupying `groups`; wired where latency_steps > 0.
  int AddLink(int from, int to, const std::vector<int>& groups, int latency_steps = 0);

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<ConflictGroup>& groups() const { return groups_; }
  // The links out of and into a node, in link order.
  const std::vector<int>& LinksFrom(int node) const { return out_[static_cast<std::size_t>(node)]; }
  const std::vector<int>& LinksInto(int node) const { return in_[static_cast<std::size_t>(node)]; }
  int NodeIndex(const std::string& id) const;  // throws std::invalid_argument if unknown

  // R: +1 in the row of b and -1 in the row of a, per link column.
  Eigen::MatrixXi RoutingMatrix() const;
  // C: a row per conflict group, 1 where the link occupies it.
  Eigen::MatrixXi ConstituencyMatrix() const;

 private:
  std::vector<Node> nodes_;
  std::vector<Link> links_;
  std::vector<ConflictGroup> groups_;
  std::vector<std::vector<int>> out_;  // per node
  std::vector<std::vector<int>> in_;
};

struct BaseStationSpec {
  std::string id;
  int receiver_capacity{1};
  int transmitter_capacity{1};
};

// The cellular network: every vehicle has an uplink to and a downlink from
// every base station. Groups: each base station's receiver (its uplinks) and
// transmitter (its downlinks), and each vehicle's transmitter and receiver
// (capacity 1 each: one hop out and one hop in per step, full duplex as in
// LTE's FDD). With v2v, a direct link between every ordered pair of
// vehicles, in the sender's transmitter and the receiver's receiver group.
Topology BuildCellular(const std::vector<std::string>& vehicle_ids, const std::vector<BaseStationSpec>& base_stations,
                       bool v2v_links);

// Wired links between base stations (docs/method.md 1.7): each direction of
// a pair is its own link and group, carrying `capacity` packets at once,
// each `latency_steps` after it enters.
struct BackhaulSpec {
  int capacity{8};
  int latency_steps{1};
  bool all_pairs{false};  // false: each base station to the next in list order, both ways
};

// A corridor of cells (docs/method.md 1.7): as BuildCellular without v2v,
// but a vehicle has radio links only to the base stations in its reach
// (reach[v], indices into base_stations; a link out of range is never
// built), and the base stations are joined by backhaul. Node order: the
// vehicles, then the base stations.
Topology BuildCorridor(const std::vector<std::string>& vehicle_ids, const std::vector<BaseStationSpec>& base_stations,
                       const std::vector<std::vector<int>>& reach, const BackhaulSpec& backhaul);

}  // namespace tandem::network
