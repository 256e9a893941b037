#include "scenario/starter_scenario.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <sstream>

#include "core/errors.h"
#include "core/number_format.h"
#include "scenario/scenario.h"
#include "scenario/sumo_config_file.h"
#include "scenario/sumo_net.h"

namespace tandem {
namespace {

constexpr double kVehicleLengthM = 5.0;
constexpr double kGapM = 10.0;
constexpr double kStepS = 0.3;
constexpr int kMaxSteps = 3000;
constexpr int kMinSteps = 40;
constexpr std::size_t kMaxStartEdges = 200;  // shortest-path searches on a large network
constexpr double kStationOffsetM = 50.0;

bool Drivable(const SumoEdge& edge) {
  return std::any_of(edge.lanes.begin(), edge.lanes.end(), [](const SumoLane& l) { return l.allows_passenger; });
}

struct Route {
  std::vector<std::string> edges;
  double length_m{0.0};
};

// From `start`, the farthest edge by shortest route (Dijkstra over edge
// lengths; an edge's cost is its own length, counted on entering it).
Route FarthestFrom(const SumoNet& net, const std::map<std::string, std::vector<std::string>>& next,
                   const std::string& start) {
  std::map<std::string, double> distance{{start, net.edges.at(start).length_m()}};
  std::map<std::string, std::string> previous;
  using Item = std::pair<double, std::string>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  queue.push({distance[start], start});
  while (!queue.empty()) {
    const auto [d, edge] = queue.top();
    queue.pop();
    if (d > distance[edge]) continue;
    const auto found = next.find(edge);
    if (found == next.end()) continue;
    for (const std::string& to : found->second) {
      const double through = d + net.edges.at(to).length_m();
      const auto known = distance.find(to);
      if (known == distance.end() || through < known->second - 1e-9) {
        distance[to] = through;
        previous[to] = edge;
        queue.push({through, to});
      }
    }
  }
  std::string farthest = start;
  for (const auto& [edge, d] : distance) {
    if (d > distance[farthest] + 1e-9) farthest = edge;
  }
  Route route;
  route.length_m = distance[farthest];
  for (std::string at = farthest;; at = previous[at]) {
    route.edges.push_back(at);
    if (at == start) break;
  }
  std::reverse(route.edges.begin(), route.edges.end());
  return route;
}

Route LongestRoute(const SumoNet& net, double platoon_length_m) {
  std::map<std::string, std::vector<std::string>> next;
  for (const auto& [from, to] : net.connections) {
    if (net.edges.count(from) && net.edges.count(to) && Drivable(net.edges.at(from)) && Drivable(net.edges.at(to))) {
      next[from].push_back(to);
    }
  }
  std::vector<std::string> starts;
  for (const auto& [id, edge] : net.edges) {
    if (Drivable(edge) && edge.length_m() >= platoon_length_m) starts.push_back(id);
  }
  // Evenly spaced starts on a large network (the ids are sorted: deterministic).
  const std::size_t stride = std::max<std::size_t>(1, starts.size() / kMaxStartEdges);
  Route best;
  for (std::size_t i = 0; i < starts.size(); i += stride) {
    Route route = FarthestFrom(net, next, starts[i]);
    if (route.length_m > best.length_m + 1e-9) best = std::move(route);
  }
  return best;
}

// The point at `along_m` on the route's lane-0 shapes, and the unit normal there.
std::pair<std::pair<double, double>, std::pair<double, double>> PointAlong(const SumoNet& net, const Route& route,
                                                                           double along_m) {
  std::pair<double, double> last{0.0, 0.0}, normal{0.0, 1.0};
  double walked = 0.0;
  for (const std::string& id : route.edges) {
    const auto& lanes = net.edges.at(id).lanes;
    if (lanes.empty() || lanes.front().shape.size() < 2) continue;
    const auto& shape = lanes.front().shape;
    for (std::size_t i = 1; i < shape.size(); ++i) {
      const double dx = shape[i].first - shape[i - 1].first;
      const double dy = shape[i].second - shape[i - 1].second;
      const double length = std::hypot(dx, dy);
      if (length <= 0.0) continue;
      normal = {-dy / length, dx / length};  // left of the driving direction
      if (walked + length >= along_m) {
        const double f = (along_m - walked) / length;
        return {{shape[i - 1].first + f * dx, shape[i - 1].second + f * dy}, normal};
      }
      walked += length;
      last = shape[i];
    }
  }
  return {last, normal};
}

double MinSpeedLimit(const SumoNet& net, const Route& route) {
  double limit = std::numeric_limits<double>::infinity();
  for (const std::string& id : route.edges) {
    for (const SumoLane& lane : net.edges.at(id).lanes) limit = std::min(limit, lane.speed_limit_mps);
  }
  return limit;
}

double TopSpeedLimit(const SumoNet& net, const Route& route) {
  double limit = 0.0;
  for (const std::string& id : route.edges) limit = std::max(limit, net.edges.at(id).speed_limit_mps());
  return limit;
}

std::string Relative(const std::filesystem::path& file, std::filesystem::path from_dir) {
  if (from_dir.empty()) from_dir = ".";
  std::error_code error;
  const std::filesystem::path relative =
      std::filesystem::relative(std::filesystem::absolute(file), std::filesystem::absolute(from_dir), error);
  return error || relative.empty() ? std::filesystem::absolute(file).string() : relative.string();
}

std::string Round(double value, double unit) { return FormatDouble(std::floor(value / unit) * unit); }

}  // namespace

std::string StarterScenarioYaml(const StarterOptions& given) {
  if (given.vehicles < 2 || given.vehicles > 200) {
    throw InputError("--vehicles " + std::to_string(given.vehicles) + ": expected a platoon of 2 to 200 vehicles");
  }
  StarterOptions options = given;
  std::optional<double> config_step_s;
  if (!options.config_file.empty()) {
    const SumoConfigFile config = ReadSumoConfigFile(options.config_file);
    if (!config.network_file) {
      throw InputError(options.config_file.string() + ": names no net-file; expected a configuration with a network");
    }
    options.network_file = *config.network_file;
    config_step_s = config.step_length_s;
  }
  const double step_s = config_step_s.value_or(kStepS);
  const SumoNet net = ReadSumoNet(options.network_file);
  const double platoon_length_m = options.vehicles * kVehicleLengthM + (options.vehicles - 1) * kGapM + 1.0;
  const Route route = LongestRoute(net, platoon_length_m);
  if (route.edges.empty()) {
    throw InputError(options.network_file.string() + ": no passenger edge is long enough (" +
                     FormatFixed(platoon_length_m, 1) + " m) to hold a platoon of " + std::to_string(options.vehicles) +
                     " vehicles; try fewer --vehicles");
  }
  const double first_edge_m = net.edges.at(route.edges.front()).length_m();
  const double leader_position_m = std::floor(std::min(first_edge_m - 0.5, platoon_length_m + 10.0));
  // Cruise below every limit on the route. The run lasts until the leader,
  // slower by 3 m/s after the reference's braking, has driven the route to
  // its end (the run ends there: summary.json's health.route_end_step).
  const double cruise_mps = std::max(1.0, std::floor(0.8 * MinSpeedLimit(net, route)));
  const double slowest_mps = std::max(1.0, cruise_mps - 3.0);
  const int steps = std::min(
      kMaxSteps, static_cast<int>(std::ceil(1.1 * (route.length_m - leader_position_m) / (slowest_mps * step_s))));
  const int steps_at_the_limit =
      static_cast<int>((route.length_m - leader_position_m) / (TopSpeedLimit(net, route) * step_s));
  if (steps_at_the_limit < kMinSteps) {
    throw InputError(options.network_file.string() + ": the longest drivable route is " +
                     FormatDouble(std::round(route.length_m)) + " m, too short for a run of " +
                     std::to_string(kMinSteps) + " steps at its speed limit");
  }
  const auto [middle, normal] = PointAlong(net, route, route.length_m / 2.0);
  const std::string name = options.name.empty() ? options.network_file.stem().stem().string() : options.name;
  const int capacity = std::max(1, options.vehicles - 1);
  std::ostringstream out;
  out << "# Written by tandem init from " << options.network_file.filename().string()
      << ": edit freely (docs/scenario.md, docs/tutorial.md).\n"
      << "name: " << name << "\n"
      << "description: A platoon of " << options.vehicles << " on the longest drivable route of "
      << options.network_file.filename().string() << " (" << FormatDouble(std::round(route.length_m)) << " m).\n"
      << "seed: 1\nsteps: " << steps << "\n"
      << (config_step_s ? "# step_length_s: the step-length of " + options.config_file.filename().string()
                        : "step_length_s: " + FormatDouble(step_s))
      << "\n\nsumo:\n"
      << (options.config_file.empty()
              ? "  network: " + Relative(options.network_file, options.scenario_file.parent_path())
              : "  # The network, route files and begin time of your SUMO configuration.\n  config: " +
                    Relative(options.config_file, options.scenario_file.parent_path()))
      << "\n  route: [";
  for (std::size_t i = 0; i < route.edges.size(); ++i) out << (i ? ", " : "") << '"' << route.edges[i] << '"';
  out << "]\n\nplatoons:\n  - id: platoon\n    lane: 0\n    leader_position_m: " << FormatDouble(leader_position_m)
      << "\n    cruise_speed_mps: " << FormatDouble(cruise_mps) << "\n    vehicles:\n";
  for (int v = 1; v <= options.vehicles; ++v) out << "      - {id: v" << v << ", length_m: 5}\n";
  out << "\n# The leader slows by 1 m/s^2 for 3 s, unannounced, then holds its speed.\n"
      << "references:\n  - vehicle: v1\n    kind: steps\n    steps:\n"
      << "      - {step: 10, accel_mps2: -1.0, announced_steps_ahead: 0}\n"
      << "      - {step: 20, accel_mps2: 0.0, announced_steps_ahead: 5}\n\n"
      << "control:\n  horizon_steps: " << ControlConfig{}.horizon_steps << "\n  desired_gap_m: " << FormatDouble(kGapM)
      << "\n\n"
      << "network:\n  phi: " << FormatDouble(NetworkConfig{}.phi)
      << "\n  tau_bar_steps: " << NetworkConfig{}.tau_bar_steps
      << "\n  horizon_steps: " << NetworkConfig{}.horizon_steps << "\n  base_stations:\n"
      << "    - {id: bs, x_m: " << Round(middle.first + kStationOffsetM * normal.first, 1.0)
      << ", y_m: " << Round(middle.second + kStationOffsetM * normal.second, 1.0) << ", receiver_capacity: " << capacity
      << ", transmitter_capacity: " << capacity << "}\n"
      << "  channel: {model: gilbert_elliott, p_success_good: 0.998, p_success_bad: 0.9, p_good_to_bad: 0.02, "
         "p_bad_to_good: 0.5}\n";
  return out.str();
}

}  // namespace tandem
