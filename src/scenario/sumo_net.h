#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

// What the scenario check needs of a SUMO network (a .net.xml): its normal
// edges with their lanes, and which edge leads to which. Read without SUMO,
// so that a broken network is an input error and never a crash inside SUMO
// (docs/reliability.md).
namespace tandem {

struct SumoLane {
  int index{};
  double length_m{};
  double speed_limit_mps{};
  bool allows_passenger{true};                   // from the lane's allow / disallow lists
  std::vector<std::pair<double, double>> shape;  // (x, y) in network coordinates, in driving direction
};

struct SumoEdge {
  std::string id;
  std::vector<SumoLane> lanes;  // by index
  double length_m() const { return lanes.empty() ? 0.0 : lanes.front().length_m; }
  double speed_limit_mps() const;  // the highest of its lanes
};

struct SumoNet {
  std::map<std::string, SumoEdge> edges;                      // normal edges only (no internal ':' edges)
  std::set<std::pair<std::string, std::string>> connections;  // (from edge, to edge)

  bool Connects(const std::string& from, const std::string& to) const { return connections.count({from, to}) > 0; }
};

// Throws InputError naming the file and what is wrong: unreadable, not a
// SUMO network (an edge or node file given instead), malformed XML, a lane
// with a missing, non-numeric or non-positive length or speed.
SumoNet ReadSumoNet(const std::filesystem::path& file);

}  // namespace tandem
