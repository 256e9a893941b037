#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/sumo/sumo_session.h"

// Private to SumoSession. libsumo.h and libtraci.h declare the same classes in
// two namespaces chosen by a macro, so each lives in its own translation unit
// behind this interface.
namespace tandem::sim {

class SumoBackend {
 public:
  virtual ~SumoBackend() = default;
  virtual void AddRoute(const std::string& route_id, const std::vector<std::string>& edges) = 0;
  virtual void AddVehicleType(const SumoVehicleType& type) = 0;
  virtual void AddVehicle(const SumoVehicleSpawn& spawn) = 0;
  virtual void Step() = 0;
  virtual double Time() = 0;
  virtual std::vector<std::string> VehicleIds() = 0;
  virtual bool HasTrafficLights() = 0;
  virtual SumoVehicleReading ReadVehicle(const std::string& vehicle_id) = 0;
  virtual void SetSpeed(const std::string& vehicle_id, double speed_mps) = 0;
  virtual int RouteIndex(const std::string& vehicle_id) = 0;
  virtual std::vector<std::string> Route(const std::string& vehicle_id) = 0;
  virtual void SetRoute(const std::string& vehicle_id, const std::vector<std::string>& edges) = 0;
  virtual std::vector<SumoCollision> Collisions() = 0;
  virtual SumoStepEvents StepEvents() = 0;
  virtual SumoAhead Ahead(const std::string& id, double look_ahead_m) = 0;
  virtual SumoVehicleAhead VehicleAhead(const std::string& id, double look_ahead_m) = 0;
  virtual std::optional<SumoLight> NextLight(const std::string& id) = 0;
  virtual std::optional<SumoNextLink> NextLinkOf(const std::string& id) = 0;
  virtual double LaneLength(const std::string& lane_id) = 0;
  virtual double Speed(const std::string& id) = 0;
  virtual void SetParameter(const std::string& vehicle_id, const std::string& key, const std::string& value) = 0;
  virtual void SetSafetyLayer(const std::string& vehicle_id, bool on) = 0;
  virtual std::string Option(const std::string& name) = 0;
  virtual double DeltaT() = 0;
  virtual std::string Version() = 0;
  // sumo-gui only, over TraCI (libsumo has no GUI): follow a vehicle; save
  // the view after the next step.
  virtual void GuiTrack(const std::string& vehicle_id);
  virtual void GuiScreenshot(const std::string& file);
  virtual void Close() = 0;
};

// Both throw the backend library's own exceptions; SumoSession translates.
std::unique_ptr<SumoBackend> MakeLibsumoBackend(const std::vector<std::string>& arguments);
// Over TraCI to a relay on 127.0.0.1 (traci_relay.h), which is listening
// already: one attempt, no retries.
std::unique_ptr<SumoBackend> MakeTraciBackend(int relay_port);

}  // namespace tandem::sim
