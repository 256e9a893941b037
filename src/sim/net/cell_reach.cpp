#include "sim/net/cell_reach.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "scenario/scenario_loader.h"
#include "scenario/sumo_net.h"

namespace tandem::sim {
namespace {

using Point = std::pair<double, double>;
using Polyline = std::vector<Point>;

// The shape of `lane` (or the edge's last lane, if it has fewer) along the
// platoon's edges, end to end; empty if an edge is unknown.
Polyline RouteShape(const SumoNet& net, const std::vector<std::string>& edges, int lane) {
  Polyline shape;
  for (const std::string& id : edges) {
    const auto edge = net.edges.find(id);
    if (edge == net.edges.end() || edge->second.lanes.empty()) return {};
    const auto& lanes = edge->second.lanes;
    const SumoLane& l = lanes[static_cast<std::size_t>(std::clamp(lane, 0, static_cast<int>(lanes.size()) - 1))];
    shape.insert(shape.end(), l.shape.begin(), l.shape.end());
  }
  return shape;
}

// The distance from p to the part of the polyline between arc lengths from_m and to_m.
double DistanceToStretch(const Polyline& line, double from_m, double to_m, const Point& p) {
  double best = INFINITY;
  double at = 0.0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const auto [ax, ay] = line[i];
    const auto [bx, by] = line[i + 1];
    const double length = std::hypot(bx - ax, by - ay);
    const double lo = std::max(from_m, at);
    const double hi = std::min(to_m, at + length);
    if (length > 0.0 && lo <= hi) {
      // The nearest point of the clipped segment [lo, hi] to p.
      const double along = ((p.first - ax) * (bx - ax) + (p.second - ay) * (by - ay)) / length;
      const double s = std::clamp(along, lo - at, hi - at) / length;
      best = std::min(best, std::hypot(ax + s * (bx - ax) - p.first, ay + s * (by - ay) - p.second));
    }
    at += length;
  }
  return best;
}

}  // namespace

std::vector<std::vector<int>> CellReach(const Scenario& scenario, const std::vector<network::NodePosition>& stations) {
  std::vector<int> every(stations.size());
  std::iota(every.begin(), every.end(), 0);
  std::vector<std::vector<int>> reach;
  std::optional<SumoNet> net;
  if (!scenario.sumo.loop && !scenario.sumo.network_file.empty()) net = ReadSumoNet(scenario.sumo.network_file);
  const double range = CellRange(scenario.network);
  const double t = scenario.duration_s();
  const double accel = std::max(0.0, scenario.control.input_bounds.max_mps2);
  for (const Platoon& platoon : scenario.platoons) {
    const Polyline shape = net ? RouteShape(*net, scenario.RouteOf(platoon), platoon.lane) : Polyline{};
    for (const VehicleSpec& vehicle : platoon.vehicles) {
      if (shape.size() < 2) {
        reach.push_back(every);
        continue;
      }
      const double from = vehicle.initial_position_m;
      const double to = from + vehicle.initial_speed_mps * t + 0.5 * accel * t * t;
      std::vector<int> mine;
      for (std::size_t b = 0; b < stations.size(); ++b) {
        if (DistanceToStretch(shape, from, to, {stations[b].x_m, stations[b].y_m}) <= range)
          mine.push_back(static_cast<int>(b));
      }
      reach.push_back(std::move(mine));
    }
  }
  return reach;
}

}  // namespace tandem::sim
