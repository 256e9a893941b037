#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tandem::sim {

// A leader slower than this for longer than kStallSeconds stands still.
constexpr double kStallSpeedMps = 0.1;
constexpr double kStallSeconds = 10.0;

// What went wrong in a run beyond the controllers' own measures: the
// `health` block of summary.json (docs/outputs.md). A run is clean when
// every count is zero; `tandem run --strict` exits 3 otherwise.
struct RunHealth {
  int platoon_collisions{};     // contacts between two members
  int background_collisions{};  // contacts of a member with a vehicle of the user's traffic
  int emergency_brakes{};       // member-steps SUMO braked harder than the vehicle may (a lane end, a red light)
  int sumo_interventions{};     // member-steps SUMO drove at another speed than commanded
  double max_intervention_mps{};
  int teleports{};
  int red_light_violations{};  // member-steps a member drove over a stop line while its signal was red
  int speed_clamps{};          // commands that would have taken a speed below zero
  int leader_stalls{};         // a leader below kStallSpeedMps for longer than kStallSeconds, no traffic holding it
  double longest_stall_s{};
  // Leader-steps whose reference traffic lowered (a red light, a vehicle
  // ahead: docs/method.md 2.8). Not trouble: how much traffic held it back.
  int traffic_capped_steps{};
  // Vehicles of the user's traffic that cut in between two members, and the
  // follower-steps they were there (the follower's radar fallback ran).
  int cut_ins{};
  int cut_in_steps{};
  // Followers held at a light or a junction to give way at that their
  // predecessor had driven over (the platoon split there, and rejoined).
  int platoon_splits{};
  // The first member that left the simulation, and when: its route ended
  // (the run ends there, completed), or SUMO removed it.
  std::optional<std::string> route_end_vehicle;
  std::optional<int> route_end_step;

  bool clean() const;
  // One line per kind of trouble, for the console (nothing when clean).
  std::vector<std::string> Warnings() const;
};

nlohmann::ordered_json HealthJson(const RunHealth& health);

}  // namespace tandem::sim
