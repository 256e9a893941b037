#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tandem::sim {

// A light that is not green is stopped for where braking at this can stop
// the vehicle kStopLineGapM short of its line; closer, the driver is
// committed and drives on, as SUMO's drivers do (docs/method.md 2.8).
constexpr double kComfortableDecelMps2 = 2.0;
constexpr double kStopLineGapM = 1.0;
inline bool CanStopComfortably(double speed_mps, double distance_m) {
  return distance_m >= speed_mps * speed_mps / (2.0 * kComfortableDecelMps2) + kStopLineGapM;
}

// Where a leader may have to stop: the rear of the vehicle ahead on its
// route, or the stop line of a red or yellow light (docs/method.md 2.8).
struct SeenAhead {
  // kGiveWay: the end of its lane, where a minor link meets a foe.
  enum class Kind { kVehicle, kRedLight, kYellowLight, kSpeedLimit, kGiveWay };
  Kind kind{Kind::kVehicle};
  double distance_m{};  // from the front bumper
  double speed_mps{};   // 0 for a stop line; a speed limit's limit
};

// What the loop reads of one vehicle at the start of a step.
struct VehicleObservation {
  double position_m{};  // front bumper, along the route
  double speed_mps{};
  double accel_mps2{};  // applied over the last step (0 before the first)
  double x_m{};         // map coordinates, for the channel's distances and the video
  double y_m{};
  double angle_deg{};
  std::string lane;
  double lane_position_m{};
  // On SUMO: a leader's vehicle ahead and next light that is not green; a
  // follower's vehicle between it and its predecessor (a cut-in), or a light
  // its predecessor passed that is no longer green (the platoon splits).
  std::vector<SeenAhead> ahead;
};

// Two vehicles in contact at a step: "a collision". Each plant says what
// contact means (docs/outputs.md); the recorder counts a pair once per
// contact, at its first step.
struct Contact {
  std::string collider;
  std::string victim;
  std::string lane;
};

// What the plant did to the members beyond their commands, since the last
// time it was asked: the run's health (docs/outputs.md "health").
struct PlantEvents {
  std::vector<std::string> emergency_braking;  // SUMO braked harder than the vehicle may (a lane end, a red light)
  std::vector<std::string> teleported;         // SUMO moved it away (a jam, a blocked lane)
  std::vector<std::string> left;               // no longer in the simulation (its route ended, or SUMO removed it)
  // SUMO drove it at another speed than commanded, by this much (m/s).
  std::vector<std::pair<std::string, double>> overridden;
  std::vector<std::string> ran_red_light;  // passed a stop line while its signal was red
};

// The vehicles' world: SUMO, or the exact vehicle model. The loop reads it,
// commands accelerations for one step, and advances it.
class Plant {
 public:
  virtual ~Plant() = default;
  virtual std::string kind() const = 0;     // "sumo" or "model"
  virtual std::string backend() const = 0;  // "libsumo", "traci"; empty for the model
  virtual std::string version() const = 0;  // SUMO's version; empty for the model
  // The time the plant gives the current states (SUMO's FCD label); NaN
  // where it has no clock of its own.
  virtual double state_time_s() const = 0;
  // Every member's state now, in member order.
  virtual std::vector<VehicleObservation> Observe() = 0;
  // The contacts in the current state.
  virtual std::vector<Contact> Contacts() const = 0;
  // What happened since the last call (the exact model: nothing ever).
  virtual PlantEvents TakeEvents() = 0;
  // Commands member `vehicle` to accelerate at accel_mps2 over the next
  // step; returns what the plant will apply: the command through the
  // actuator lag of the scenario (none by default), and less where the
  // speed would go below zero.
  virtual double Command(std::size_t vehicle, double speed_mps, double accel_mps2) = 0;
  // Moves every vehicle one step on.
  virtual void Advance() = 0;
};

}  // namespace tandem::sim
