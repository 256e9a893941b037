#include "scenario/scenario_loader.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <set>

#include "core/errors.h"
#include "core/number_format.h"
#include "scenario/cells_section.h"
#include "scenario/control_section.h"
#include "scenario/sumo_config_file.h"
#include "scenario/sumo_net.h"
#include "scenario/sumo_section.h"
#include "scenario/yaml_fields.h"

namespace tandem {
namespace {

using scenario_detail::ReadCacc;
using scenario_detail::ReadControl;
using scenario_detail::ReadPloeg;
using scenario_detail::ReadVehicle;

using scenario_detail::kMostHorizonSteps;

using scenario_detail::MapReader;
using scenario_detail::RouteFacts;

constexpr double kDefaultLeaderPositionM = 100.0;
constexpr double kDefaultCruiseSpeedMps = 25.0;
// SUMO 1.15 did not insert a vehicle less than about 0.25 m behind another
// (measured with speed mode 0 and equal speeds); twice that is required.
constexpr double kMinInsertionGapM = 0.5;

// Vehicles start at the desired gap behind each other, at cruise speed, unless
// the file gives their positions or speeds.
// The facts of the route a platoon drives, once its route is known.
using RouteFactsOf = std::function<RouteFacts(MapReader&, const std::vector<std::string>&)>;

// The default gap between initial bumpers is the one the followers track:
// control.desired_gap_m plus control.time_headway_s times the vehicle's speed.
Platoon ReadPlatoon(MapReader reader, const ControlConfig& control, std::set<std::string>& seen_ids,
                    const SumoSetup& sumo, const RouteFactsOf& facts_of) {
  Platoon platoon;
  platoon.id = reader.Name("id");
  if (reader.Has("route")) {
    platoon.route_edges = reader.TextList("route");
    reader.Check(!sumo.loop, "route",
                 "no route of its own in a scenario with sumo.loop (every platoon drives the loop)");
  }
  const RouteFacts route = facts_of(reader, platoon.route_edges.empty() ? sumo.route_edges : platoon.route_edges);
  platoon.lane = reader.Integer("lane", 0);
  // The start lane only: on the way, SUMO's lane changes take the lanes the
  // route needs (docs/method.md 3).
  const std::string first_edge_lanes =
      route.first_edge_lanes == 1 ? "1 lane" : std::to_string(route.first_edge_lanes) + " lanes";
  reader.Check(platoon.lane >= 0 && platoon.lane < route.first_edge_lanes, "lane",
               "a lane index from 0 to " + std::to_string(route.first_edge_lanes - 1) + " (the route's first edge '" +
                   route.first_edge + "' has " + first_edge_lanes + ")");
  const double speed_limit_mps = route.SpeedLimit(platoon.lane);
  const double leader_position_m = reader.Number("leader_position_m", kDefaultLeaderPositionM);
  const double cruise_speed_mps = reader.Number("cruise_speed_mps", kDefaultCruiseSpeedMps);
  reader.Check(cruise_speed_mps >= 0.0, "cruise_speed_mps", "a speed >= 0 (SUMO vehicles cannot reverse)");

  for (MapReader vehicle_reader : reader.ChildList("vehicles", true)) {
    VehicleSpec vehicle;
    vehicle.id = vehicle_reader.Name("id");
    vehicle_reader.Check(seen_ids.insert(vehicle.id).second, "id", "a vehicle id not used before");
    vehicle.length_m = vehicle_reader.Number("length_m", 5.0);
    vehicle_reader.Check(vehicle.length_m > 0.0, "length_m", "a length > 0");
    vehicle.vtype = vehicle_reader.Text("vtype", "");
    vehicle.initial_speed_mps = vehicle_reader.Number("speed_mps", cruise_speed_mps);
    double default_position_m = leader_position_m;
    if (!platoon.vehicles.empty()) {
      const VehicleSpec& ahead = platoon.vehicles.back();
      default_position_m = ahead.initial_position_m - ahead.length_m - control.desired_gap_m -
                           control.time_headway_s * vehicle.initial_speed_mps;
    }
    vehicle.initial_position_m = vehicle_reader.Number("position_m", default_position_m);
    vehicle_reader.Check(vehicle.initial_speed_mps >= 0.0 && vehicle.initial_speed_mps <= speed_limit_mps, "speed_mps",
                         "a speed from 0 to the speed limit of lane " + std::to_string(platoon.lane) + " of '" +
                             route.first_edge + "' (" + FormatDouble(speed_limit_mps) +
                             " m/s; SUMO inserts no vehicle faster), set here or by the platoon's cruise_speed_mps");
    // Unset, the position is the default behind the vehicle ahead: say so,
    // since the file shows no value to blame.
    const std::string defaulted =
        vehicle_reader.Has("position_m")
            ? ""
            : "; unset, it defaults to " + FormatDouble(default_position_m) +
                  " m (the rear of the vehicle ahead less the desired gap): move the platoon's leader_position_m "
                  "forward";
    vehicle_reader.Check(
        vehicle.initial_position_m - vehicle.length_m >= 0.0 && vehicle.initial_position_m <= route.first_edge_length_m,
        "position_m",
        "a position from the vehicle's length to the length of the route's first edge '" + route.first_edge + "' (" +
            FormatFixed(route.first_edge_length_m, 1) + " m), so that it starts on the route" + defaulted);
    if (!platoon.vehicles.empty()) {
      const VehicleSpec& ahead = platoon.vehicles.back();
      vehicle_reader.Check(
          vehicle.initial_position_m <= ahead.initial_position_m - ahead.length_m - kMinInsertionGapM, "position_m",
          "a position behind the rear of '" + ahead.id + "' with a gap of at least " + FormatDouble(kMinInsertionGapM) +
              " m (platoon order: leader first; SUMO 1.15 refused insertion below about 0.25 m; the default gap is "
              "control.desired_gap_m)");
    }
    vehicle_reader.Finish();
    platoon.vehicles.push_back(vehicle);
  }
  reader.Finish();
  return platoon;
}

bool IsLeader(const std::vector<Platoon>& platoons, const std::string& id) {
  return std::any_of(platoons.begin(), platoons.end(), [&](const Platoon& p) { return p.vehicles.front().id == id; });
}

ReferenceProfile ReadReference(MapReader reader, const Scenario& scenario, const std::set<std::string>& vehicle_ids) {
  ReferenceProfile reference;
  reference.vehicle = reader.Text("vehicle");
  reader.Check(vehicle_ids.count(reference.vehicle) == 1, "vehicle", "the id of a vehicle in 'platoons'");
  reader.Check(IsLeader(scenario.platoons, reference.vehicle), "vehicle",
               "a platoon leader (only leaders follow an input reference)");
  const std::string kind = reader.Choice("kind", {"steps", "sinusoid"}, "steps");
  if (kind == "steps") {
    reference.kind = ReferenceKind::kSteps;
    int previous_step = -1;
    for (MapReader step_reader : reader.ChildList("steps", true)) {
      ReferenceStep step;
      step.step = step_reader.Integer("step");
      step_reader.Check(step.step > previous_step && step.step < scenario.steps, "step",
                        "a step after the previous one and before 'steps' (" + std::to_string(scenario.steps) + ")");
      step.accel_mps2 = step_reader.Number("accel_mps2");
      step_reader.Check(step.accel_mps2 >= scenario.control.input_bounds.min_mps2 &&
                            step.accel_mps2 <= scenario.control.input_bounds.max_mps2,
                        "accel_mps2", "an acceleration within control.input_bounds");
      step.announced_steps_ahead = step_reader.Integer("announced_steps_ahead", 0);
      step_reader.Check(step.announced_steps_ahead >= 0 && step.announced_steps_ahead <= step.step,
                        "announced_steps_ahead", "a whole number from 0 to the step itself");
      step_reader.Finish();
      previous_step = step.step;
      reference.steps.push_back(step);
    }
  } else {
    reference.kind = ReferenceKind::kSinusoid;
    reference.amplitude_mps = reader.Number("amplitude_mps");
    reader.Check(reference.amplitude_mps >= 0.0, "amplitude_mps", "an amplitude >= 0");
    reference.frequency_hz = reader.Number("frequency_hz");
    reader.Check(reference.frequency_hz > 0.0, "frequency_hz", "a frequency > 0");
    reference.start_step = reader.Integer("start_step", 0);
    reader.Check(reference.start_step >= 0, "start_step", "a step >= 0");
  }
  reader.Finish();
  return reference;
}

double Probability(MapReader& reader, const std::string& key, double fallback) {
  const double p = reader.Number(key, fallback);
  reader.Check(p >= 0.0 && p <= 1.0, key, "a probability from 0 to 1");
  return p;
}

ChannelConfig ReadChannel(MapReader reader) {
  ChannelConfig channel;
  const std::string model = reader.Choice("model", {"gilbert_elliott", "iid"}, "gilbert_elliott");
  channel.kind = model == "iid" ? ChannelKind::kIid : ChannelKind::kGilbertElliott;
  channel.p_success_good = Probability(reader, "p_success_good", channel.p_success_good);
  if (channel.kind == ChannelKind::kGilbertElliott) {
    channel.p_success_bad = Probability(reader, "p_success_bad", channel.p_success_bad);
    channel.p_good_to_bad = Probability(reader, "p_good_to_bad", channel.p_good_to_bad);
    channel.p_bad_to_good = Probability(reader, "p_bad_to_good", channel.p_bad_to_good);
  }
  if (auto path_loss = reader.Child("path_loss")) {
    channel.path_loss.enabled = true;
    channel.path_loss.midpoint_m = path_loss->Number("midpoint_m", channel.path_loss.midpoint_m);
    path_loss->Check(channel.path_loss.midpoint_m > 0.0, "midpoint_m", "a distance > 0");
    channel.path_loss.width_m = path_loss->Number("width_m", channel.path_loss.width_m);
    path_loss->Check(channel.path_loss.width_m > 0.0, "width_m", "a distance > 0");
    path_loss->Finish();
  }
  reader.Finish();
  return channel;
}

// Predecessor -> follower in every platoon (docs/method.md 2.1's default topology).
std::vector<FlowSpec> DefaultFlows(const std::vector<Platoon>& platoons) {
  std::vector<FlowSpec> flows;
  for (const Platoon& platoon : platoons) {
    for (std::size_t i = 1; i < platoon.vehicles.size(); ++i) {
      flows.push_back({platoon.vehicles[i - 1].id, platoon.vehicles[i].id, 1, std::nullopt});
    }
  }
  return flows;
}

NetworkConfig ReadNetwork(std::optional<MapReader> maybe_reader, const Scenario& scenario,
                          const std::set<std::string>& vehicle_ids) {
  NetworkConfig network;
  network.flows = DefaultFlows(scenario.platoons);
  if (!maybe_reader) return network;
  MapReader& reader = *maybe_reader;
  network.phi = reader.Number("phi", network.phi);
  reader.Check(network.phi > 0.0 && network.phi < 1.0, "phi", "a reliability strictly between 0 and 1");
  network.reliability_split = reader.Choice("reliability_split", {"per_hop", "path"}, "per_hop") == "path"
                                  ? ReliabilitySplit::kPath
                                  : ReliabilitySplit::kPerHop;
  network.tau_bar_steps = reader.Integer("tau_bar_steps", network.tau_bar_steps);
  reader.Check(network.tau_bar_steps >= 1, "tau_bar_steps", "a delay bound >= 1 step");
  network.horizon_steps = reader.Integer("horizon_steps", network.horizon_steps);
  reader.Check(network.horizon_steps >= 1 && network.horizon_steps <= kMostHorizonSteps, "horizon_steps",
               "a horizon of 1 to " + std::to_string(kMostHorizonSteps) + " steps");
  network.v2v_links = reader.Boolean("v2v_links", network.v2v_links);

  std::set<std::string> node_ids = vehicle_ids;
  for (MapReader bs_reader : reader.ChildList("base_stations", false)) {
    BaseStation bs;
    bs.id = bs_reader.Name("id");
    bs_reader.Check(node_ids.insert(bs.id).second, "id", "an id not used by a vehicle or another base station");
    bs.x_m = bs_reader.Number("x_m");
    bs.y_m = bs_reader.Number("y_m");
    bs.receiver_capacity = bs_reader.Integer("receiver_capacity", 1);
    bs_reader.Check(bs.receiver_capacity >= 1, "receiver_capacity", "a capacity >= 1");
    bs.transmitter_capacity = bs_reader.Integer("transmitter_capacity", 1);
    bs_reader.Check(bs.transmitter_capacity >= 1, "transmitter_capacity", "a capacity >= 1");
    bs_reader.Finish();
    network.base_stations.push_back(bs);
  }
  if (auto channel = reader.Child("channel")) network.channel = ReadChannel(*channel);
  scenario_detail::ReadCorridor(reader, network);

  auto read_endpoint = [&](MapReader& r, const std::string& key) {
    const std::string id = r.Text(key);
    r.Check(vehicle_ids.count(id) == 1, key, "the id of a vehicle in 'platoons'");
    return id;
  };
  if (reader.Has("flows")) {
    network.flows.clear();
    for (MapReader flow_reader : reader.ChildList("flows", true)) {
      FlowSpec flow;
      flow.from = read_endpoint(flow_reader, "from");
      flow.to = read_endpoint(flow_reader, "to");
      flow_reader.Check(flow.from != flow.to, "to", "a receiver other than the sender");
      flow.period_steps = flow_reader.Integer("period_steps", 1);
      flow_reader.Check(flow.period_steps >= 1, "period_steps", "a period >= 1 step");
      if (flow_reader.Has("fixed_delay_steps")) {
        flow.fixed_delay_steps = flow_reader.Integer("fixed_delay_steps");
        flow_reader.Check(*flow.fixed_delay_steps >= 0, "fixed_delay_steps", "a delay >= 0 steps");
      } else {
        flow_reader.Integer("fixed_delay_steps", 0);  // marks the optional key as known
      }
      flow_reader.Finish();
      network.flows.push_back(flow);
    }
  } else {
    reader.ChildList("flows", false);
  }
  for (MapReader forced_reader : reader.ChildList("forced_delays", false)) {
    ForcedDelay forced;
    forced.from = read_endpoint(forced_reader, "from");
    forced.to = read_endpoint(forced_reader, "to");
    const bool has_flow = std::any_of(network.flows.begin(), network.flows.end(),
                                      [&](const FlowSpec& f) { return f.from == forced.from && f.to == forced.to; });
    forced_reader.Check(has_flow, "to", "the receiver of a flow from '" + forced.from + "' in network.flows");
    forced.sent_step = forced_reader.Integer("sent_step");
    forced_reader.Check(forced.sent_step >= 0 && forced.sent_step < scenario.steps, "sent_step",
                        "a step from 0 to steps - 1");
    forced.delay_steps = forced_reader.Integer("delay_steps");
    forced_reader.Check(forced.delay_steps >= 1, "delay_steps", "a delay >= 1 step");
    forced_reader.Finish();
    network.forced_delays.push_back(forced);
  }
  reader.Finish();
  return network;
}

// Platoons on the same lane of the same first edge must not overlap. A run
// longer than its route is fine: it ends, completed, where the first
// member's route ends (summary.json's health.route_end_step).
void CheckPlatoonsApart(MapReader& root, const Scenario& scenario) {
  for (std::size_t a = 0; a < scenario.platoons.size(); ++a) {
    for (std::size_t b = a + 1; b < scenario.platoons.size(); ++b) {
      const Platoon& p = scenario.platoons[a];
      const Platoon& q = scenario.platoons[b];
      if (p.lane != q.lane || scenario.RouteOf(p).front() != scenario.RouteOf(q).front()) continue;
      for (const VehicleSpec& u : p.vehicles) {
        for (const VehicleSpec& v : q.vehicles) {
          const bool apart = u.initial_position_m < v.initial_position_m - v.length_m ||
                             v.initial_position_m < u.initial_position_m - u.length_m;
          root.Check(apart, "platoons",
                     "platoons that do not overlap on a lane ('" + u.id + "' of '" + p.id + "' and '" + v.id +
                         "' of '" + q.id + "' overlap on lane " + std::to_string(p.lane) + ")");
        }
      }
    }
  }
}

// Every follower hears its predecessor through a flow, and a scheduled flow
// needs a base station or direct links to move on.
void CheckNetworkServesThePlatoons(MapReader& root, const Scenario& scenario) {
  const NetworkConfig& net = scenario.network;
  std::optional<MapReader> section = root.Child("network");
  MapReader& reader = section ? *section : root;
  const std::string prefix = section ? "" : "network.";
  for (const Platoon& platoon : scenario.platoons) {
    for (std::size_t i = 1; i < platoon.vehicles.size(); ++i) {
      const std::string& from = platoon.vehicles[i - 1].id;
      const std::string& to = platoon.vehicles[i].id;
      const bool heard = std::any_of(net.flows.begin(), net.flows.end(),
                                     [&](const FlowSpec& f) { return f.from == from && f.to == to; });
      const bool reversed = std::any_of(net.flows.begin(), net.flows.end(),
                                        [&](const FlowSpec& f) { return f.from == to && f.to == from; });
      reader.Check(heard, prefix + "flows",
                   "a flow from each follower's predecessor to it: '" + to + "' has none from '" + from + "'" +
                       (reversed ? " (a flow runs the other way, from '" + to + "' to '" + from + "')" : ""));
    }
  }
  const bool scheduled =
      std::any_of(net.flows.begin(), net.flows.end(), [](const FlowSpec& f) { return !f.fixed_delay_steps; });
  reader.Check(!scheduled || !net.base_stations.empty() || net.v2v_links, prefix + "base_stations",
               "a base station, or network.v2v_links: true, so that scheduled flows can move");
}

}  // namespace

Scenario LoadScenario(const std::filesystem::path& file, const ScenarioLoadOptions& options) {
  if (LooksLikeSumoConfig(file)) {
    throw InputError(file.string() +
                     ": a SUMO configuration, not a Tandem scenario; expected a scenario (YAML, "
                     "docs/scenario.md). `tandem init --sumocfg " +
                     file.filename().string() + "` writes one that uses it (sumo.config)");
  }
  MapReader root = scenario_detail::OpenYamlFile(file.string(), options.overrides);
  Scenario scenario;
  scenario.source_file = file;
  scenario.name = root.Name("name");
  scenario.description = root.Text("description", "");
  const int seed = root.Integer("seed");
  root.Check(seed >= 0, "seed", "a seed >= 0");
  scenario.seed = static_cast<std::uint64_t>(seed);
  scenario.steps = root.Integer("steps");
  root.Check(scenario.steps >= 1, "steps", "a number of steps >= 1");
  const std::filesystem::path scenario_dir = std::filesystem::absolute(file).parent_path();
  auto sumo = root.Child("sumo");
  if (!sumo) root.Fail("sumo", "a mapping with 'network' and 'route'");
  std::optional<double> config_step_length_s;
  scenario.sumo = scenario_detail::ReadSumo(*sumo, scenario_dir, config_step_length_s);
  // A user's SUMO configuration may give the step; the scenario may repeat it.
  scenario.step_length_s = root.Number("step_length_s", config_step_length_s);
  if (config_step_length_s) {
    root.Check(std::abs(scenario.step_length_s - *config_step_length_s) < 1e-9, "step_length_s",
               "the step-length of " + scenario.sumo.config_file->filename().string() + " (" +
                   FormatDouble(*config_step_length_s) + " s), or no step_length_s");
  }
  // SUMO counts time in whole milliseconds.
  const double milliseconds = scenario.step_length_s * 1000.0;
  root.Check(scenario.step_length_s >= 0.001 && scenario.step_length_s <= 10.0 &&
                 std::abs(milliseconds - std::round(milliseconds)) < 1e-6,
             "step_length_s", "a whole number of milliseconds from 0.001 s (SUMO's resolution) to 10 s");
  // SUMO inserts the platoons at the first step; between steps it would wait for the next one.
  const double begin_steps = scenario.sumo.begin_s / scenario.step_length_s;
  sumo->Check(std::abs(begin_steps - std::round(begin_steps)) < 1e-6, "begin_s",
              "a whole number of steps of " + FormatDouble(scenario.step_length_s) + " s (got " +
                  FormatDouble(scenario.sumo.begin_s) + " s" +
                  (scenario.sumo.config_file ? ", from " + scenario.sumo.config_file->filename().string() : "") + ")");
  std::optional<SumoNet> net;
  if (options.check_sumo_network) {
    net = ReadSumoNet(scenario.sumo.network_file);
    scenario_detail::CheckRoute(*sumo, "route", scenario.sumo.route_edges, *net, scenario.sumo.network_file);
    const auto& route = scenario.sumo.route_edges;
    sumo->Check(
        !scenario.sumo.loop || net->Connects(route.back(), route.front()), "loop",
        "false, or a route whose last edge '" + route.back() + "' leads back to its first '" + route.front() + "'");
  }
  auto facts_of = [&](MapReader& reader, const std::vector<std::string>& edges) {
    if (!net) return RouteFacts{};
    scenario_detail::CheckRoute(reader, "route", edges, *net, scenario.sumo.network_file);
    return scenario_detail::FactsOf(edges, *net);
  };

  // Control first: platoon defaults use its desired gap.
  scenario.control = ReadControl(root.Child("control"));
  std::set<std::string> vehicle_ids;
  for (MapReader platoon_reader : root.ChildList("platoons", true)) {
    scenario.platoons.push_back(ReadPlatoon(platoon_reader, scenario.control, vehicle_ids, scenario.sumo, facts_of));
  }
  CheckPlatoonsApart(root, scenario);
  std::set<std::string> leaders;
  for (MapReader reference_reader : root.ChildList("references", false)) {
    scenario.references.push_back(ReadReference(reference_reader, scenario, vehicle_ids));
    reference_reader.Check(leaders.insert(scenario.references.back().vehicle).second, "vehicle",
                           "at most one reference per vehicle");
  }
  scenario.cacc = ReadCacc(root.Child("cacc"));
  scenario.ploeg = ReadPloeg(root.Child("ploeg"));
  scenario.vehicle = ReadVehicle(root.Child("vehicle"));
  scenario.network = ReadNetwork(root.Child("network"), scenario, vehicle_ids);
  CheckNetworkServesThePlatoons(root, scenario);
  root.Finish();
  return scenario;
}

std::vector<std::string> VehicleIds(const Scenario& scenario) {
  std::vector<std::string> ids;
  for (const Platoon& platoon : scenario.platoons) {
    for (const VehicleSpec& vehicle : platoon.vehicles) ids.push_back(vehicle.id);
  }
  return ids;
}

}  // namespace tandem
