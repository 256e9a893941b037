#include "sim/record/run_health.h"

#include "core/number_format.h"

namespace tandem::sim {
namespace {

// "1 collision", "3 collisions".
std::string Count(int n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

bool RunHealth::clean() const {
  return platoon_collisions == 0 && background_collisions == 0 && emergency_brakes == 0 && sumo_interventions == 0 &&
         teleports == 0 && red_light_violations == 0 && speed_clamps == 0 && leader_stalls == 0;
}

std::vector<std::string> RunHealth::Warnings() const {
  std::vector<std::string> lines;
  if (platoon_collisions > 0) {
    lines.push_back(Count(platoon_collisions, "collision", "collisions") + " between platoon vehicles");
  }
  if (background_collisions > 0) {
    lines.push_back(Count(background_collisions, "collision", "collisions") +
                    " of a platoon vehicle with background traffic");
  }
  if (emergency_brakes > 0) {
    lines.push_back(Count(emergency_brakes, "emergency brake", "emergency brakes") +
                    " by SUMO (a lane end, a red light, or a vehicle ahead; see sumo.log)");
  }
  if (sumo_interventions > 0) {
    lines.push_back("SUMO drove a platoon vehicle otherwise than commanded at " +
                    Count(sumo_interventions, "vehicle-step", "vehicle-steps") + " (by up to " +
                    FormatFixed(max_intervention_mps, 3) + " m/s)");
  }
  if (teleports > 0) lines.push_back(Count(teleports, "teleport", "teleports") + " of platoon vehicles");
  if (red_light_violations > 0) {
    lines.push_back(Count(red_light_violations, "platoon vehicle", "platoon vehicles") + " drove over a red light");
  }
  if (speed_clamps > 0) {
    lines.push_back(Count(speed_clamps, "command", "commands") + " would have taken a speed below zero (clamped)");
  }
  if (leader_stalls > 0) {
    lines.push_back("a leader stood still for longer than " + FormatDouble(kStallSeconds) + " s (" +
                    Count(leader_stalls, "stall", "stalls") + ", the longest " + FormatFixed(longest_stall_s, 1) +
                    " s)");
  }
  return lines;
}

nlohmann::ordered_json HealthJson(const RunHealth& h) {
  using Json = nlohmann::ordered_json;
  return {{"clean", h.clean()},
          {"platoon_collisions", h.platoon_collisions},
          {"background_collisions", h.background_collisions},
          {"emergency_brakes", h.emergency_brakes},
          {"sumo_interventions", h.sumo_interventions},
          {"max_intervention_mps", h.max_intervention_mps},
          {"teleports", h.teleports},
          {"red_light_violations", h.red_light_violations},
          {"speed_clamps", h.speed_clamps},
          {"leader_stalls", h.leader_stalls},
          {"longest_stall_s", h.longest_stall_s},
          {"traffic_capped_steps", h.traffic_capped_steps},
          {"cut_ins", h.cut_ins},
          {"cut_in_steps", h.cut_in_steps},
          {"platoon_splits", h.platoon_splits},
          {"route_end_vehicle", h.route_end_vehicle ? Json(*h.route_end_vehicle) : Json()},
          {"route_end_step", h.route_end_step ? Json(*h.route_end_step) : Json()}};
}

}  // namespace tandem::sim
