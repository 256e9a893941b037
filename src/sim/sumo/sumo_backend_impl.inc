// The SumoBackend for one of SUMO's two C++ APIs. Included by
// libsumo_backend.cpp and libtraci_backend.cpp after libsumo.h or libtraci.h,
// which set LIBSUMO_NAMESPACE to libsumo or libtraci. Not a header: it
// defines code, once per API.
namespace tandem::sim {
namespace {

namespace api = LIBSUMO_NAMESPACE;

class ApiBackend : public SumoBackend {
 public:
  ~ApiBackend() override { Close(); }

  void AddRoute(const std::string& route_id, const std::vector<std::string>& edges) override {
    api::Route::add(route_id, edges);
  }

  void AddVehicleType(const SumoVehicleType& type) override {
    api::VehicleType::copy(type.copy_of, type.id);
    api::VehicleType::setLength(type.id, type.length_m);
    // Small gaps and hard braking let SUMO's insertion accept a tight platoon;
    // after insertion speed mode 0 bypasses the car-following model anyway.
    api::VehicleType::setMinGap(type.id, 0.0);
    api::VehicleType::setTau(type.id, 0.01);
    api::VehicleType::setAccel(type.id, 10.0);
    api::VehicleType::setDecel(type.id, 10.0);
    api::VehicleType::setEmergencyDecel(type.id, 10.0);
    api::VehicleType::setImperfection(type.id, 0.0);
    api::VehicleType::setSpeedFactor(type.id, 1.0);
    api::VehicleType::setSpeedDeviation(type.id, 0.0);
    api::VehicleType::setMaxSpeed(type.id, 100.0);
  }

  void AddVehicle(const SumoVehicleSpawn& spawn) override {
    api::Vehicle::add(spawn.id, spawn.route_id, spawn.type_id, "now", std::to_string(spawn.lane),
                      FormatDouble(spawn.position_m), FormatDouble(spawn.speed_mps));
    if (spawn.commanded) api::Vehicle::setSpeedMode(spawn.id, 0);
    api::Vehicle::setColor(spawn.id, libsumo::TraCIColor(spawn.colour.r, spawn.colour.g, spawn.colour.b, 255));
    // Strategic lane changes only (the lanes its route needs), never for
    // speed or to keep right: the platoon drives the lanes its route needs.
    api::Vehicle::setLaneChangeMode(spawn.id, 0b01);
  }

  void SetParameter(const std::string& id, const std::string& key, const std::string& value) override {
    api::Vehicle::setParameter(id, key, value);
  }

  void Step() override { api::Simulation::step(); }
  double Time() override { return api::Simulation::getTime(); }
  std::vector<std::string> VehicleIds() override { return api::Vehicle::getIDList(); }

  SumoVehicleReading ReadVehicle(const std::string& id) override {
    SumoVehicleReading reading;
    const auto position = api::Vehicle::getPosition(id);
    reading.x_m = position.x;
    reading.y_m = position.y;
    reading.angle_deg = api::Vehicle::getAngle(id);
    reading.speed_mps = api::Vehicle::getSpeed(id);
    reading.lane_position_m = api::Vehicle::getLanePosition(id);
    reading.odometer_m = api::Vehicle::getDistance(id);
    reading.lane_id = api::Vehicle::getLaneID(id);
    return reading;
  }

  void SetSpeed(const std::string& id, double speed_mps) override { api::Vehicle::setSpeed(id, speed_mps); }
  int RouteIndex(const std::string& id) override { return api::Vehicle::getRouteIndex(id); }
  std::vector<std::string> Route(const std::string& id) override { return api::Vehicle::getRoute(id); }
  void SetRoute(const std::string& id, const std::vector<std::string>& edges) override {
    api::Vehicle::setRoute(id, edges);
  }

  std::vector<SumoCollision> Collisions() override {
    std::vector<SumoCollision> collisions;
    for (const auto& c : api::Simulation::getCollisions()) {
      collisions.push_back({c.collider, c.victim, c.lane, c.pos});
    }
    return collisions;
  }

  SumoStepEvents StepEvents() override {
    return {api::Simulation::getEmergencyStoppingVehiclesIDList(), api::Simulation::getStartingTeleportIDList(),
            api::Simulation::getArrivedIDList()};
  }

  SumoAhead Ahead(const std::string& id, double look_ahead_m) override {
    SumoAhead ahead;
    const auto [leader, gap] = api::Vehicle::getLeader(id, look_ahead_m);
    if (!leader.empty()) {
      ahead.vehicle_id = leader;
      ahead.vehicle_gap_m = gap;
      ahead.vehicle_speed_mps = api::Vehicle::getSpeed(leader);
    }
    const std::vector<libsumo::TraCINextTLSData> lights = api::Vehicle::getNextTLS(id);
    if (!lights.empty()) {
      ahead.light_distance_m = lights.front().dist;
      ahead.light_state = lights.front().state;
    }
    return ahead;
  }

  double Speed(const std::string& id) override { return api::Vehicle::getSpeed(id); }

  SumoVehicleAhead VehicleAhead(const std::string& id, double look_ahead_m) override {
    const auto [leader, gap] = api::Vehicle::getLeader(id, look_ahead_m);
    return {leader, gap};
  }

  std::string Option(const std::string& name) override { return api::Simulation::getOption(name); }
  double DeltaT() override { return api::Simulation::getDeltaT(); }
  std::string Version() override { return api::Simulation::getVersion().second; }

  void Close() override {
    if (!open_) return;
    open_ = false;
    try {
      api::Simulation::close();
    } catch (...) {
      // Closing a connection that SUMO already dropped: nothing is left to flush.
    }
  }

 protected:
  bool open_{true};
};

}  // namespace
}  // namespace tandem::sim
