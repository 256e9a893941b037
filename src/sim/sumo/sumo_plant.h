#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/vehicle_model.h"
#include "scenario/scenario.h"
#include "sim/parts/plant.h"
#include "sim/parts/platoon_members.h"
#include "sim/sumo/sumo_gui.h"
#include "sim/sumo/sumo_session.h"

namespace tandem::sim {

struct SumoPlantOptions {
  std::filesystem::path out_dir;  // fcd.xml and sumo.log go here
  std::optional<int> traci_port;
  std::string traci_host{"localhost"};
  double traci_timeout_s{60.0};
  double traci_connect_timeout_s{10.0};
  bool quiet{false};
  // Start a sumo-gui and connect to it over TraCI (tandem run --gui); its
  // view follows the first leader, and is saved to `screenshot` half-way.
  bool gui{false};
  std::optional<std::filesystem::path> screenshot;
};

// A member whose speed after a step differs from its command by more than
// this was driven by SUMO (far above SUMO's own rounding).
constexpr double kInterventionToleranceMps = 1e-4;
// A follower's position is corrected where its odometer gap to its
// predecessor differs from the gap SUMO measures by more than kGapDriftM:
// through a junction, members on different internal lanes drive different
// lengths. On one lane the two agree to rounding, and nothing changes.
constexpr double kGapDriftM = 0.01;
constexpr double kGapLookAheadM = 150.0;
// A stop line this close beyond what a vehicle drives in a step counts as
// reached: one it was this close to and no longer sees, it drove over.
constexpr double kStopLineReachM = 2.0;
// A follower looks for a junction to give way at within this of its lane's
// end (stopping from 14 m/s at 2 m/s^2 takes 49 m).
constexpr double kGiveWayLookAheadM = 60.0;
// How far ahead a leader looks for a vehicle to stop behind (a red light is
// seen at any distance): more than braking from 30 m/s at 2 m/s^2 needs.
constexpr double kLookAheadM = 300.0;

// SUMO as the plant (docs/method.md 3): it owns the SumoSession, inserts the
// platoons on the scenario's route, and reads positions as the initial
// position plus SUMO's odometer. Contacts are SUMO's own collision events.
class SumoPlant : public Plant {
 public:
  SumoPlant(const Scenario& scenario, const std::vector<Member>& members, const SumoPlantOptions& options);

  std::string kind() const override { return "sumo"; }
  std::string backend() const override { return session_.backend_name(); }
  std::string version() const override { return session_.sumo_version(); }
  double state_time_s() const override { return session_.state_time_s(); }
  std::vector<VehicleObservation> Observe() override;
  std::vector<Contact> Contacts() const override;
  PlantEvents TakeEvents() override;
  double Command(std::size_t vehicle, double speed_mps, double accel_mps2) override;
  void Advance() override;

 private:
  void NoteStepEvents();
  // Corrects member i's position to the gap SUMO measures to its
  // predecessor; returns a vehicle that cut in between them, if any.
  std::vector<SeenAhead> MeasureGap(std::size_t i, double odometer_m, const VehicleObservation& predecessor);
  // Member i's next light, as read this step: a red one it passed since
  // the last step is noted; for a follower, one its predecessor passed that
  // is not green now is returned, to stop at.
  std::optional<SeenAhead> WatchLight(std::size_t i, const std::optional<SumoLight>& light, double speed_mps,
                                      double predecessor_front_m, double predecessor_speed_mps);
  // For a follower near its lane's end: the junction there, where it must
  // give way now while its predecessor drove over.
  std::optional<SeenAhead> GiveWayBetween(const SumoVehicleReading& r, double predecessor_front_m,
                                          double predecessor_speed_mps, const std::string& id);

  const Scenario& scenario_;
  const std::vector<Member>& members_;
  std::unique_ptr<SumoGuiProcess> gui_;  // before session_: it outlives the connection to it
  SumoSession session_;
  std::vector<ActuatorLag> lags_;
  std::vector<double> commanded_speeds_;  // per member, for the next step; NaN before the first command
  // Per member: what its position along the route (initial position plus
  // odometer) is corrected by, so that its gap to its predecessor is the
  // one SUMO measures (a radar's).
  std::vector<double> drift_m_;
  std::vector<char> safety_layer_;  // per follower: SUMO's safety layer on (something between it and its predecessor)
  // Per member: its next light when last observed, and its speed then.
  std::vector<std::optional<SumoLight>> last_light_;
  std::vector<double> last_speed_mps_;
  std::map<std::string, double> lane_lengths_;  // read once per lane
  bool has_lights_{true};
  PlantEvents events_;  // since TakeEvents
  std::optional<std::filesystem::path> screenshot_;
  int steps_advanced_{0};
};

SumoOptions SumoOptionsFor(const Scenario& scenario, const SumoPlantOptions& options);

// The names, colours and routes the plant gives SUMO, shared with the run's
// .sumocfg: a platoon's colour is the palette's entry at its index.
Rgb PlatoonColour(const Scenario& scenario, const Platoon& platoon);
std::string SumoRouteId(const Platoon& platoon);
std::string SumoTypeId(const VehicleSpec& vehicle);
std::vector<std::string> SumoRouteEdges(const Scenario& scenario, const Platoon& platoon);

}  // namespace tandem::sim
