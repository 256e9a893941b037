#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/palette.h"

namespace tandem::sim {

struct SumoOptions {
  std::filesystem::path network_file;
  double step_length_s{0.3};
  std::optional<std::filesystem::path> fcd_output;  // SUMO's own FCD output
  std::optional<std::filesystem::path> log_file;    // SUMO's messages, warnings and errors
  std::optional<int> traci_port;                    // connect with libtraci instead of libsumo
  bool quiet{false};                                // no SUMO warnings on the console (collisions are counted anyway)
  std::string traci_host{"localhost"};
  // The longest a TraCI call may wait for the server's reply, and the
  // longest Tandem tries to connect, before the run ends with a failure that
  // says so.
  double traci_timeout_s{60.0};
  double traci_connect_timeout_s{10.0};
  std::vector<std::filesystem::path> additional_files;  // SUMO's --additional-files (vehicle types, ...)
  std::vector<std::filesystem::path> route_files;       // SUMO's --route-files (background traffic)
  std::optional<std::filesystem::path> tripinfo_output;
  std::optional<std::filesystem::path> emission_output;  // also equips every vehicle with an emissions device
  std::vector<std::string> extra_args;                   // passed as they are, last
  double begin_s{0.0};                                   // SUMO's time at the first step
  std::uint64_t seed{0};  // SUMO's own RNG (Tandem's runs draw nothing from it: no driver imperfection)
};

// The command-line options Tandem gives SUMO (without the binary name). A
// sumo or sumo-gui started for --traci must get the same options, plus
// --remote-port.
std::vector<std::string> SumoArguments(const SumoOptions& options);

struct SumoVehicleType {
  std::string id;
  double length_m{5.0};
  std::string copy_of{"DEFAULT_VEHTYPE"};  // a type defined in SUMO, e.g. by an additional file
};

struct SumoVehicleSpawn {
  std::string id;
  std::string route_id;
  std::string type_id;
  int lane{0};
  double position_m{0.0};  // front bumper, on the route's first edge
  double speed_mps{0.0};
  // Tandem commands its speed every step. False leaves the vehicle to its
  // type's car-following model (the peer tests' CC model).
  bool commanded{true};
  // SUMO's safety layer under the commanded speed (docs/method.md 2.8): on
  // for a leader, off for a follower until a foreign vehicle is between it
  // and its predecessor (SetSafetyLayer).
  bool safety_layer{false};
  Rgb colour;  // its platoon's (core/palette.h), in SUMO and sumo-gui
};

struct SumoVehicleReading {
  double x_m{};  // SUMO's network coordinates (front bumper)
  double y_m{};
  double angle_deg{};
  double speed_mps{};
  double lane_position_m{};
  double odometer_m{};  // distance driven since insertion
  std::string lane_id;
};

struct SumoCollision {
  std::string collider;
  std::string victim;
  std::string lane_id;
  double lane_position_m{};
};

// The vehicle ahead on a vehicle's lanes, within a look-ahead (none: empty id).
struct SumoVehicleAhead {
  std::string id;
  double gap_m{};  // its rear bumper from our front bumper
};

// The next traffic light on a vehicle's route: its stop line and the state
// of the vehicle's signal there.
struct SumoLight {
  std::string id;  // the light's id and the link's index: "J3:2"
  double distance_m{};
  char state{'G'};  // SUMO's letter: r, y, G, g, u, o, O, s
};

// What lies ahead of a vehicle on its route: the vehicle ahead on its lanes
// within the look-ahead (none: empty id), and the next traffic light.
struct SumoAhead {
  std::string vehicle_id;
  double vehicle_gap_m{};  // its rear bumper from our front bumper
  double vehicle_speed_mps{};
  std::optional<SumoLight> light;  // the next one
  // Speed limits along the route, as (distance, limit): the lane it drives
  // now (distance 0) and the next lane it enters (a junction's internal
  // lane, slower through a turn).
  std::vector<std::pair<double, double>> speed_limits;
  // The end of its lane, where it must give way now (a minor link with a
  // foe approaching: SumoNextLink).
  std::optional<double> yield_distance_m;
};

// The link a vehicle takes next on its route: how far its lane's end is,
// the lane it enters (a junction's internal lane), and whether it must give
// way there now.
struct SumoNextLink {
  double distance_m{};
  std::string lane;
  bool must_yield{false};
};

// Vehicles SUMO acted on in the last step, beyond its commands.
struct SumoStepEvents {
  std::vector<std::string> emergency_stopping;
  std::vector<std::string> starting_teleport;
  std::vector<std::string> arrived;
};

class SumoBackend;
struct TraciLink;

// The only code in Tandem that touches the libsumo and libtraci APIs.
// libsumo's API is static, so at most one session may be open at a time; the
// application owns it. Every libsumo exception is rethrown as RuntimeFailure
// with the vehicle, the SUMO time and what was being done.
class SumoSession {
 public:
  explicit SumoSession(const SumoOptions& options);
  ~SumoSession();
  SumoSession(const SumoSession&) = delete;
  SumoSession& operator=(const SumoSession&) = delete;

  void AddRoute(const std::string& route_id, const std::vector<std::string>& edges);
  void AddVehicleType(const SumoVehicleType& type);
  // Inserts at the next Step, with SUMO's speed and lane-change checks off
  // (speed mode 0, lane-change mode 0), so that commands apply exactly.
  void AddVehicle(const SumoVehicleSpawn& spawn);

  void Step();
  double time_s() const;  // SUMO's clock: the time of the next step to execute
  // The time at which the current vehicle states were computed: the label
  // SUMO's FCD output gives them (one step behind time_s()).
  double state_time_s() const;
  bool HasVehicle(const std::string& vehicle_id) const;
  bool HasTrafficLights() const;  // anywhere in the network
  SumoVehicleReading ReadVehicle(const std::string& vehicle_id) const;
  // Applies accel_mps2 over the next step exactly, by setting the next speed
  // to v + T u (docs/method.md 3: setAcceleration does not reproduce the model).
  // Returns the acceleration that SUMO will apply: the command, or less where
  // it would take the speed below zero.
  double CommandAcceleration(const std::string& vehicle_id, double current_speed_mps, double accel_mps2);
  std::vector<SumoCollision> Collisions() const;  // those SUMO detected in the last step
  SumoStepEvents StepEvents() const;              // the vehicles' events of the last step
  SumoAhead Ahead(const std::string& vehicle_id, double look_ahead_m) const;
  SumoVehicleAhead VehicleAhead(const std::string& vehicle_id, double look_ahead_m) const;
  std::optional<SumoLight> NextLight(const std::string& vehicle_id) const;
  std::optional<SumoNextLink> NextLink(const std::string& vehicle_id) const;
  double LaneLength(const std::string& lane_id) const;
  double Speed(const std::string& vehicle_id) const;  // any vehicle's, also the user's traffic
  // Sets a vehicle's parameter, e.g. "carFollowModel.ccpsa" of SUMO's CC model.
  void SetParameter(const std::string& vehicle_id, const std::string& key, const std::string& value);
  void SetSafetyLayer(const std::string& vehicle_id, bool on);

  // For a route that is a cycle (a ring road): when less than one lap is
  // left ahead of the vehicle, one more lap is appended, so the platoon can
  // drive for as long as the run lasts. Cheap when nothing is due: the
  // route's length is cached, and only the route index is read.
  void ExtendLoopRoute(const std::string& vehicle_id, const std::vector<std::string>& lap);

  // sumo-gui only: the view follows the vehicle; the view is saved as a
  // PNG after the next step.
  void GuiTrack(const std::string& vehicle_id);
  void GuiScreenshot(const std::filesystem::path& file);

  std::string backend_name() const;  // "libsumo" or "traci"
  std::string sumo_version() const;
  double step_length_s() const { return options_.step_length_s; }

 private:
  SumoOptions options_;
  // Over TraCI only: checks the server's messages, and ends any call that
  // waits too long or hides an interrupt.
  std::unique_ptr<TraciLink> traci_;
  std::unique_ptr<SumoBackend> backend_;
  std::map<std::string, std::size_t> loop_route_lengths_;  // per vehicle, for ExtendLoopRoute
};

}  // namespace tandem::sim
