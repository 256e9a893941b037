#pragma once

#include <limits>
#include <vector>

#include "control/traffic_cap.h"
#include "scenario/scenario.h"
#include "sim/parts/plant.h"
#include "sim/parts/platoon_members.h"

namespace tandem::sim {

// The reference a leader tracks at step k, position and speed now and the
// inputs over its horizon.
struct LeaderTarget {
  double position_m{};
  double speed_mps{};
  std::vector<double> inputs;
  bool capped{false};  // traffic held the leader back at this step: its inputs or its speed lowered
  // Re-anchored on the leader (traffic holds it, or it is catching up):
  // speed_mps is then what it should drive, not its reference's.
  bool anchored{false};
  // Anywhere the target is not the scenario's reference: anchored now, or
  // running behind it since an anchor.
  bool moved{false};
  // The lowest speed limit within the horizon's reach, where the plant reads them.
  double max_speed_mps{std::numeric_limits<double>::infinity()};
};

// How platoon members drive among SUMO's traffic (docs/method.md 2.8,
// Tandem's extension): a leader's reference, and a follower's radar mode.
// Where the plant sees a place to stop ahead (a red light, a vehicle ahead),
// the scenario's reference inputs are lowered so that the leader can stop
// before it (control/traffic_cap.h), and the reference is re-anchored on
// the leader: it tracks its reference's speed profile from where traffic
// let it be, instead of racing to the position the reference had planned.
// The anchor holds until the leader is back at its reference's speed; from
// then on the reference runs that far behind the scenario's. Where nothing
// is ahead, the scenario's reference is returned untouched.
class TrafficRules {
 public:
  TrafficRules(const Scenario& scenario, const std::vector<Member>& members);
  // Member i (a leader) at step k, whose reference inputs from k on are
  // `reference_inputs` (as its controller knows them).
  LeaderTarget At(int k, std::size_t i, const VehicleObservation& observed, std::vector<double> reference_inputs);
  // A follower's radar mode (docs/method.md 2.8), called for the followers
  // in platoon order each step. A follower is in it while a vehicle has cut
  // in ahead of it (observed[i].ahead), while its predecessor is in it, and
  // after that until its gap and speed errors are back within half its
  // relative-state box. Its planned inputs are then lowered as a leader's
  // are behind a vehicle: behind the intruder with a short standstill gap
  // and time gap (it opens the gap), behind its predecessor with the
  // platoon's desired gap and no time gap (it closes in without racing).
  // Nothing outside radar mode, or where the plan keeps the distance.
  std::optional<std::vector<double>> RadarInputs(std::size_t i, const std::vector<VehicleObservation>& observed,
                                                 const std::vector<double>& planned_inputs);

 private:
  const std::vector<Member>& members_;
  control::TrafficCapParams params_;
  double vehicle_gap_m_;           // at rest behind a vehicle ahead: the platoon's own gap
  double max_accel_mps2_{};        // the driver model's a_max: the leader's input bound
  std::vector<double> offset_m_;   // per member: how far its reference runs behind the scenario's
  std::vector<char> catching_up_;  // per member: anchored, and below its reference's speed
  std::vector<char> radar_;        // per member: in radar mode at its last call
  RelativeStateBounds bounds_;
};

}  // namespace tandem::sim
