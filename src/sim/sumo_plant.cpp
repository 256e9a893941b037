#include "sim/sumo_plant.h"

#include "core/errors.h"
#include "core/number_format.h"

namespace tandem::sim {
namespace {

constexpr const char* kRouteId = "tandem_route";

void InsertVehicles(SumoSession& session, const Scenario& scenario, const std::vector<Member>& members) {
  // A loop starts two laps long; ExtendLoopRoute keeps it so.
  std::vector<std::string> route = scenario.sumo.route_edges;
  if (scenario.sumo.loop) route.insert(route.end(), scenario.sumo.route_edges.begin(), scenario.sumo.route_edges.end());
  session.AddRoute(kRouteId, route);
  for (const Member& m : members) {
    const std::string type_id = "tandem_" + m.spec->id;
    session.AddVehicleType({type_id, m.spec->length_m});
    session.AddVehicle({m.spec->id, kRouteId, type_id, m.platoon->lane, m.spec->initial_position_m,
                        m.spec->initial_speed_mps});
  }
  session.Step();  // SUMO inserts the vehicles during this step
  for (const Member& m : members) {
    if (!session.HasVehicle(m.spec->id)) {
      throw InputError("SUMO did not insert vehicle '" + m.spec->id + "' at " +
                       FormatDouble(m.spec->initial_position_m) + " m on lane " +
                       std::to_string(m.platoon->lane) + " of edge '" + scenario.sumo.route_edges.front() +
                       "'; check that the position fits on the first edge and the lane exists (see sumo.log)");
    }
  }
}

}  // namespace

SumoOptions SumoOptionsFor(const Scenario& scenario, const SumoPlantOptions& options) {
  SumoOptions sumo;
  sumo.network_file = scenario.sumo.network_file;
  sumo.step_length_s = scenario.step_length_s;
  sumo.fcd_output = options.out_dir / "fcd.xml";
  sumo.log_file = options.out_dir / "sumo.log";
  sumo.traci_port = options.traci_port;
  sumo.traci_host = options.traci_host;
  sumo.quiet = options.quiet || options.relay_warnings;
  sumo.seed = scenario.seed;
  return sumo;
}

SumoPlant::SumoPlant(const Scenario& scenario, const std::vector<Member>& members, const SumoPlantOptions& options)
    : scenario_(scenario),
      members_(members),
      session_(SumoOptionsFor(scenario, options)),
      lags_(members.size(), ActuatorLag(scenario.vehicle.actuator_lag_s, scenario.step_length_s)) {
  if (options.relay_warnings) log_tail_.emplace(options.out_dir / "sumo.log");
  InsertVehicles(session_, scenario, members);
}

std::vector<std::string> SumoPlant::TakeWarnings() {
  return log_tail_ ? log_tail_->NewLines("Warning:") : std::vector<std::string>{};
}

std::vector<VehicleObservation> SumoPlant::Observe() {
  std::vector<VehicleObservation> observed;
  observed.reserve(members_.size());
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Member& m = members_[i];
    const SumoVehicleReading r = session_.ReadVehicle(m.spec->id);
    observed.push_back({m.spec->initial_position_m + r.odometer_m, r.speed_mps, lags_[i].applied_mps2(), r.x_m, r.y_m,
                        r.angle_deg, r.lane_id, r.lane_position_m});
  }
  return observed;
}

std::vector<Contact> SumoPlant::Contacts() const {
  std::vector<Contact> contacts;
  for (const SumoCollision& c : session_.Collisions()) contacts.push_back({c.collider, c.victim, c.lane_id});
  return contacts;
}

double SumoPlant::Command(std::size_t vehicle, double speed_mps, double accel_mps2) {
  ActuatorLag& lag = lags_[vehicle];
  const double applied = session_.CommandAcceleration(members_[vehicle].spec->id, speed_mps, lag.Apply(accel_mps2));
  lag.Correct(applied);
  return applied;
}

void SumoPlant::Advance() {
  session_.Step();
  if (!scenario_.sumo.loop) return;
  for (const Member& m : members_) session_.ExtendLoopRoute(m.spec->id, scenario_.sumo.route_edges);
}

}  // namespace tandem::sim
