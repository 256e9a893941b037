#include "sim/sumo/sumo_plant.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "core/errors.h"
#include "core/number_format.h"
#include "sim/sumo/sumo_config.h"

namespace tandem::sim {
namespace {

void InsertVehicles(SumoSession& session, const Scenario& scenario, const std::vector<Member>& members) {
  std::set<std::string> added;
  for (const Member& m : members) {
    const std::string route_id = SumoRouteId(*m.platoon);
    if (added.insert(route_id).second) session.AddRoute(route_id, SumoRouteEdges(scenario, *m.platoon));
    const std::string type_id = SumoTypeId(*m.spec);
    session.AddVehicleType(
        {type_id, m.spec->length_m, m.spec->vtype.empty() ? std::string("DEFAULT_VEHTYPE") : m.spec->vtype});
    session.AddVehicle({m.spec->id, route_id, type_id, m.platoon->lane, m.spec->initial_position_m,
                        m.spec->initial_speed_mps, true, m.is_leader(), PlatoonColour(scenario, *m.platoon)});
  }
  session.Step();  // SUMO inserts the vehicles during this step
  for (const Member& m : members) {
    if (!session.HasVehicle(m.spec->id)) {
      throw InputError("SUMO did not insert vehicle '" + m.spec->id + "' at " +
                       FormatDouble(m.spec->initial_position_m) + " m on lane " + std::to_string(m.platoon->lane) +
                       " of edge '" + scenario.RouteOf(*m.platoon).front() +
                       "'; check that the position fits on the first edge and the lane exists (see sumo.log)");
    }
  }
}

// What a leader sees ahead, as the controllers take it (docs/method.md 2.8).
std::vector<SeenAhead> SeenAheadOf(const SumoAhead& ahead) {
  std::vector<SeenAhead> seen;
  if (!ahead.vehicle_id.empty()) {
    seen.push_back({SeenAhead::Kind::kVehicle, std::max(0.0, ahead.vehicle_gap_m), ahead.vehicle_speed_mps});
  }
  if (ahead.light) {
    // SUMO's states: r red, u red-yellow, y yellow; G, g, s, o, O let it pass.
    const char state = ahead.light->state;
    if (state == 'r' || state == 'R' || state == 'u') {
      seen.push_back({SeenAhead::Kind::kRedLight, ahead.light->distance_m, 0.0});
    } else if (state == 'y' || state == 'Y') {
      seen.push_back({SeenAhead::Kind::kYellowLight, ahead.light->distance_m, 0.0});
    }
  }
  for (const auto& [distance_m, limit_mps] : ahead.speed_limits) {
    seen.push_back({SeenAhead::Kind::kSpeedLimit, std::max(0.0, distance_m), limit_mps});
  }
  if (ahead.yield_distance_m) seen.push_back({SeenAhead::Kind::kGiveWay, std::max(0.0, *ahead.yield_distance_m), 0.0});
  return seen;
}

SumoPlantOptions WithPort(SumoPlantOptions options, int port) {
  options.traci_port = port;
  options.traci_host = "localhost";
  return options;
}

}  // namespace

Rgb PlatoonColour(const Scenario& scenario, const Platoon& platoon) {
  return PaletteRgb(static_cast<std::size_t>(&platoon - scenario.platoons.data()));
}

std::string SumoRouteId(const Platoon& platoon) {
  return platoon.route_edges.empty() ? "tandem_route" : "tandem_route_" + platoon.id;
}

std::string SumoTypeId(const VehicleSpec& vehicle) { return "tandem_" + vehicle.id; }

std::vector<std::string> SumoRouteEdges(const Scenario& scenario, const Platoon& platoon) {
  // A loop starts two laps long; ExtendLoopRoute keeps it so.
  std::vector<std::string> route = scenario.RouteOf(platoon);
  if (scenario.sumo.loop) route.insert(route.end(), scenario.sumo.route_edges.begin(), scenario.sumo.route_edges.end());
  return route;
}

SumoOptions SumoOptionsFor(const Scenario& scenario, const SumoPlantOptions& options) {
  SumoOptions sumo;
  sumo.network_file = scenario.sumo.network_file;
  sumo.step_length_s = scenario.step_length_s;
  sumo.fcd_output = options.out_dir / "fcd.xml";
  sumo.log_file = options.out_dir / "sumo.log";
  sumo.traci_port = options.traci_port;
  sumo.traci_host = options.traci_host;
  sumo.traci_timeout_s = options.traci_timeout_s;
  sumo.traci_connect_timeout_s = options.traci_connect_timeout_s;
  sumo.quiet = options.quiet;
  sumo.seed = scenario.seed;
  sumo.begin_s = scenario.sumo.begin_s;
  sumo.additional_files = scenario.sumo.additional_files;
  sumo.route_files = scenario.sumo.route_files;
  if (scenario.sumo.outputs.tripinfo) sumo.tripinfo_output = options.out_dir / "tripinfo.xml";
  if (scenario.sumo.outputs.emission) sumo.emission_output = options.out_dir / "emission.xml";
  sumo.extra_args = scenario.sumo.extra_args;
  return sumo;
}

SumoPlant::SumoPlant(const Scenario& scenario, const std::vector<Member>& members, const SumoPlantOptions& options)
    : scenario_(scenario),
      members_(members),
      gui_(options.gui ? std::make_unique<SumoGuiProcess>(SumoArguments(SumoOptionsFor(scenario, options))) : nullptr),
      session_(SumoOptionsFor(scenario, gui_ ? WithPort(options, gui_->port()) : options)),
      lags_(members.size(), ActuatorLag(scenario.vehicle.actuator_lag_s, scenario.step_length_s)),
      commanded_speeds_(members.size(), std::numeric_limits<double>::quiet_NaN()),
      drift_m_(members.size(), 0.0),
      safety_layer_(members.size(), 0),
      last_light_(members.size()),
      last_speed_mps_(members.size(), 0.0) {
  WriteSumoConfig(options.out_dir, scenario, members, SumoOptionsFor(scenario, options));
  InsertVehicles(session_, scenario, members);
  has_lights_ = session_.HasTrafficLights();
  if (gui_ && !members.empty()) {
    session_.GuiTrack(members.front().spec->id);
    screenshot_ = options.screenshot;
  }
}

std::vector<VehicleObservation> SumoPlant::Observe() {
  std::vector<VehicleObservation> observed;
  observed.reserve(members_.size());
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Member& m = members_[i];
    const SumoVehicleReading r = session_.ReadVehicle(m.spec->id);
    // SUMO's safety layer, or its end-of-lane stop, drove otherwise.
    const double deviation = std::abs(r.speed_mps - commanded_speeds_[i]);
    if (deviation > kInterventionToleranceMps) events_.overridden.emplace_back(m.spec->id, deviation);
    // Members come in platoon order: the predecessor's observation is made.
    std::vector<SeenAhead> between;
    const VehicleObservation* predecessor =
        m.predecessor && *m.predecessor < observed.size() ? &observed[*m.predecessor] : nullptr;
    if (predecessor) between = MeasureGap(i, r.odometer_m, *predecessor);
    // After MeasureGap: it corrects the drift through a junction.
    const double position_m = m.spec->initial_position_m + r.odometer_m + drift_m_[i];
    // A foreign vehicle promised nothing: SUMO's safety layer watches it.
    // Not a light: SUMO's hard brake at a red line is more than the
    // followers behind can answer; the follower decides (traffic_rules).
    if (m.predecessor && between.empty() == static_cast<bool>(safety_layer_[i])) {
      safety_layer_[i] = !between.empty();
      session_.SetSafetyLayer(m.spec->id, !between.empty());
    }
    // A leader's light comes with what it sees ahead: one query a step.
    std::optional<SumoAhead> ahead;
    if (m.is_leader()) ahead = session_.Ahead(m.spec->id, kLookAheadM);
    // A network without lights (the paper's road) costs no query per member.
    const std::optional<SumoLight> light =
        ahead ? ahead->light : (has_lights_ ? session_.NextLight(m.spec->id) : std::nullopt);
    const double predecessor_front_m = predecessor ? predecessor->position_m - position_m : -1.0;
    const double predecessor_speed_mps = predecessor ? predecessor->speed_mps : 0.0;
    std::optional<SeenAhead> stop = WatchLight(i, light, r.speed_mps, predecessor_front_m, predecessor_speed_mps);
    if (!stop && predecessor) stop = GiveWayBetween(r, predecessor_front_m, predecessor_speed_mps, m.spec->id);
    if (stop && between.empty()) between.push_back(*stop);
    observed.push_back({position_m, r.speed_mps, lags_[i].applied_mps2(), r.x_m, r.y_m, r.angle_deg, r.lane_id,
                        r.lane_position_m, std::move(between)});
    if (ahead) observed.back().ahead = SeenAheadOf(*ahead);
  }
  return observed;
}

std::vector<Contact> SumoPlant::Contacts() const {
  // Only the platoons' contacts count: background traffic is the user's.
  std::vector<Contact> contacts;
  for (const SumoCollision& c : session_.Collisions()) {
    const bool ours = std::any_of(members_.begin(), members_.end(),
                                  [&](const Member& m) { return m.spec->id == c.collider || m.spec->id == c.victim; });
    if (ours) contacts.push_back({c.collider, c.victim, c.lane_id});
  }
  return contacts;
}

std::vector<SeenAhead> SumoPlant::MeasureGap(std::size_t i, double odometer_m, const VehicleObservation& predecessor) {
  const Member& m = members_[i];
  const Member& pred = members_[*m.predecessor];
  const SumoVehicleAhead ahead = session_.VehicleAhead(m.spec->id, kGapLookAheadM);
  const double odometer_gap_m =
      predecessor.position_m - pred.spec->length_m - (m.spec->initial_position_m + odometer_m + drift_m_[i]);
  if (ahead.id == pred.spec->id) {
    if (std::abs(odometer_gap_m - ahead.gap_m) > kGapDriftM) drift_m_[i] += odometer_gap_m - ahead.gap_m;
    return {};
  }
  // Another vehicle between it and its predecessor: a cut-in, as its radar
  // sees it (docs/method.md 2.8). Elsewhere (another lane, inside a
  // junction) nothing is measured this step.
  const bool between = !ahead.id.empty() && ahead.gap_m < odometer_gap_m;
  if (!between) return {};
  return {{SeenAhead::Kind::kVehicle, std::max(0.0, ahead.gap_m), session_.Speed(ahead.id)}};
}

std::optional<SeenAhead> SumoPlant::WatchLight(std::size_t i, const std::optional<SumoLight>& light, double speed_mps,
                                               double predecessor_front_m, double predecessor_speed_mps) {
  const std::string& id = members_[i].spec->id;
  const std::optional<SumoLight>& last = last_light_[i];
  // The stop line it was about to reach is no longer ahead: it drove over.
  const bool passed = last && last->distance_m <= last_speed_mps_[i] * scenario_.step_length_s + kStopLineReachM &&
                      (!light || light->id != last->id);
  if (passed && (last->state == 'r' || last->state == 'u')) events_.ran_red_light.push_back(id);
  last_light_[i] = light;
  last_speed_mps_[i] = speed_mps;
  // A follower whose signal is not green, and whose predecessor drives over
  // the line (it is over it or past it, or committed: too close to stop
  // comfortably): the follower may have to stop there.
  if (!light || predecessor_front_m < 0.0) return std::nullopt;
  const double predecessor_to_line_m = light->distance_m - predecessor_front_m;
  if (predecessor_to_line_m >= 0.0 && CanStopComfortably(predecessor_speed_mps, predecessor_to_line_m)) {
    return std::nullopt;
  }
  if (light->state == 'r' || light->state == 'u') return SeenAhead{SeenAhead::Kind::kRedLight, light->distance_m, 0.0};
  if (light->state == 'y') return SeenAhead{SeenAhead::Kind::kYellowLight, light->distance_m, 0.0};
  return std::nullopt;
}

std::optional<SeenAhead> SumoPlant::GiveWayBetween(const SumoVehicleReading& r, double predecessor_front_m,
                                                   double predecessor_speed_mps, const std::string& id) {
  // Only near its lane's end: a junction further ahead is the
  // predecessor's to meet first.
  if (r.lane_id.empty() || r.lane_id.front() == ':') return std::nullopt;
  auto length = lane_lengths_.find(r.lane_id);
  if (length == lane_lengths_.end()) length = lane_lengths_.emplace(r.lane_id, session_.LaneLength(r.lane_id)).first;
  if (length->second - r.lane_position_m > kGiveWayLookAheadM) return std::nullopt;
  const std::optional<SumoNextLink> link = session_.NextLink(id);
  if (!link || !link->must_yield) return std::nullopt;
  // As at a light: the predecessor drove over (or is committed to).
  const double predecessor_to_line_m = link->distance_m - predecessor_front_m;
  if (predecessor_to_line_m >= 0.0 && CanStopComfortably(predecessor_speed_mps, predecessor_to_line_m)) {
    return std::nullopt;
  }
  return SeenAhead{SeenAhead::Kind::kGiveWay, std::max(0.0, link->distance_m), 0.0};
}

PlantEvents SumoPlant::TakeEvents() { return std::exchange(events_, {}); }

void SumoPlant::NoteStepEvents() {
  const SumoStepEvents step = session_.StepEvents();
  auto members_among = [&](const std::vector<std::string>& ids, std::vector<std::string>& into) {
    for (const std::string& id : ids) {
      if (std::any_of(members_.begin(), members_.end(), [&](const Member& m) { return m.spec->id == id; })) {
        into.push_back(id);
      }
    }
  };
  members_among(step.emergency_stopping, events_.emergency_braking);
  members_among(step.starting_teleport, events_.teleported);
  members_among(step.arrived, events_.left);
}

double SumoPlant::Command(std::size_t vehicle, double speed_mps, double accel_mps2) {
  ActuatorLag& lag = lags_[vehicle];
  const double applied = session_.CommandAcceleration(members_[vehicle].spec->id, speed_mps, lag.Apply(accel_mps2));
  lag.Correct(applied);
  commanded_speeds_[vehicle] = speed_mps + scenario_.step_length_s * applied;
  return applied;
}

void SumoPlant::Advance() {
  if (screenshot_ && ++steps_advanced_ == std::max(1, scenario_.steps / 2)) {
    session_.GuiTrack(members_.front().spec->id);  // again: SUMO's view settles on the network at first
    session_.GuiScreenshot(*screenshot_);
  }
  session_.Step();
  NoteStepEvents();
  if (!scenario_.sumo.loop) return;
  for (const Member& m : members_) session_.ExtendLoopRoute(m.spec->id, scenario_.sumo.route_edges);
}

}  // namespace tandem::sim
