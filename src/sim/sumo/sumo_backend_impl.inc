// The SumoBackend for one of SUMO's two C++ APIs. Included by
// libsumo_backend.cpp and libtraci_backend.cpp after libsumo.h or libtraci.h,
// which set LIBSUMO_NAMESPACE to libsumo or libtraci. Not a header: it
// defines code, once per API.
namespace tandem::sim {
namespace {

namespace api = LIBSUMO_NAMESPACE;

// SUMO's safety layer under Tandem's commanded speeds, the last resort
// (docs/method.md 2.8): SUMO's safe speed to the vehicle ahead and its
// lane's speed limit (bit 0), and a hard brake before a red light (bit 4).
// Acceleration and deceleration limits (bits 1 and 2) stay off: the
// commanded input is the plant input. Right of way at junctions without
// lights (bit 3) stays off too: SUMO then slows at every minor link, with
// or without a foe, and the leader's reference does not anticipate it yet.
// Every step that SUMO drives otherwise than commanded is counted.
constexpr int kSafetyLayerSpeedMode = 0b010001;

class ApiBackend : public SumoBackend {
 public:
  ~ApiBackend() override { Close(); }

  void AddRoute(const std::string& route_id, const std::vector<std::string>& edges) override {
    api::Route::add(route_id, edges);
  }

  void AddVehicleType(const SumoVehicleType& type) override {
    api::VehicleType::copy(type.copy_of, type.id);
    api::VehicleType::setLength(type.id, type.length_m);
    // Small gaps and hard braking let SUMO's insertion accept a tight platoon,
    // and keep SUMO's safe speed (the safety layer below) out of the way of
    // every gap that is not about to close.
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
    if (spawn.commanded) SetSafetyLayer(spawn.id, spawn.safety_layer);
    api::Vehicle::setColor(spawn.id, libsumo::TraCIColor(spawn.colour.r, spawn.colour.g, spawn.colour.b, 255));
    // Strategic lane changes only (the lanes its route needs), never for
    // speed or to keep right: the platoon drives the lanes its route needs.
    api::Vehicle::setLaneChangeMode(spawn.id, 0b01);
  }

  void SetParameter(const std::string& id, const std::string& key, const std::string& value) override {
    api::Vehicle::setParameter(id, key, value);
  }

  // Speed mode 0 trusts the commanded speed alone: within a platoon the
  // robust DMPC's constraints keep the gap (docs/method.md 2.2).
  void SetSafetyLayer(const std::string& id, bool on) override {
    api::Vehicle::setSpeedMode(id, on ? kSafetyLayerSpeedMode : 0);
  }

  void Step() override { api::Simulation::step(); }
  double Time() override { return api::Simulation::getTime(); }
  std::vector<std::string> VehicleIds() override { return api::Vehicle::getIDList(); }
  bool HasTrafficLights() override { return !api::TrafficLight::getIDList().empty(); }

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
    ahead.light = NextLight(id);
    ahead.speed_limits.emplace_back(0.0, api::Vehicle::getAllowedSpeed(id));
    if (const std::optional<SumoNextLink> next = NextLink(id)) {
      ahead.speed_limits.emplace_back(next->distance_m, api::Lane::getMaxSpeed(next->lane));
      if (next->must_yield) ahead.yield_distance_m = next->distance_m;
    }
    return ahead;
  }

  std::optional<SumoNextLink> NextLinkOf(const std::string& id) override { return NextLink(id); }
  double LaneLength(const std::string& lane_id) override { return api::Lane::getLength(lane_id); }

  double Speed(const std::string& id) override { return api::Vehicle::getSpeed(id); }

  // The lane a vehicle enters next along its route, and how far ahead: from
  // a normal lane, the junction's internal lane towards the next lane of its
  // best continuation (SUMO 1.15 has no getNextLinks); and whether it must
  // yield there now: a link without priority (a minor road, a left turn on
  // green) that SUMO says is not open or has a foe approaching. Nothing on
  // an internal lane, or where the route needs a lane change first.
  std::optional<SumoNextLink> NextLink(const std::string& id) {
    const std::string lane = api::Vehicle::getLaneID(id);
    if (lane.empty() || lane.front() == ':') return std::nullopt;
    for (const libsumo::TraCIBestLanesData& best : api::Vehicle::getBestLanes(id)) {
      if (best.laneID != lane) continue;
      const auto next = std::find_if(best.continuationLanes.begin(), best.continuationLanes.end(),
                                     [&](const std::string& l) { return l != lane && !l.empty(); });
      if (next == best.continuationLanes.end()) return std::nullopt;
      const double distance_m = api::Lane::getLength(lane) - api::Vehicle::getLanePosition(id);
      for (const libsumo::TraCIConnection& link : api::Lane::getLinks(lane)) {
        if (link.approachedLane != *next) continue;
        const bool must_yield = !link.hasPrio && (!link.isOpen || link.hasFoe);
        return SumoNextLink{distance_m, link.approachedInternal.empty() ? *next : link.approachedInternal, must_yield};
      }
      return std::nullopt;
    }
    return std::nullopt;
  }

  std::optional<SumoLight> NextLight(const std::string& id) override {
    const std::vector<libsumo::TraCINextTLSData> lights = api::Vehicle::getNextTLS(id);
    if (lights.empty()) return std::nullopt;
    const libsumo::TraCINextTLSData& next = lights.front();
    return SumoLight{next.id + ":" + std::to_string(next.tlIndex), next.dist, next.state};
  }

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
