#pragma once

#include <vector>

#include "control/method.h"
#include "scenario/scenario.h"
#include "sim/parts/controllers.h"
#include "sim/parts/network.h"
#include "sim/parts/platoon_members.h"
#include "sim/platoon/platoon_mail.h"
#include "sim/platoon/traffic_rules.h"

namespace tandem::sim {

// The linear CACCs that Plexe ships (docs/method.md 2.6): the leader applies
// its reference; each follower applies the PATH CACC (cacc*) or Ploeg's
// (ploeg*) with what it knows of its predecessor and its leader:
// - cacc, ploeg: the newest beacon its packets delivered over the scenario's
//   network, scheduled and lost like the DMPC's messages; the leader's beacon
//   is relayed down the platoon in each message. Before the first delivery it
//   holds the common initial knowledge: the initial speed and no acceleration.
// - cacc-ideal, ploeg-ideal: Plexe's ideal network, never lost, with Plexe's
//   timing: the current speed and the acceleration applied over the last
//   step, as SUMO's CC model reads them from the other vehicles.
// - cacc-oracle: the beacons of this same step, over the same-step link,
//   which no causal network is (the PATH CACC with zero latency).
// Whatever the network, a follower uses the newest beacon it holds of its
// predecessor, and of its leader the newer of the one the leader sent it
// directly and the one its predecessor relayed.
// Gap and own speed come from the vehicle's own sensors; Ploeg's law takes
// the predecessor's speed by radar too, as Plexe's does.
class CaccPlatoon : public Controllers {
 public:
  CaccPlatoon(const Scenario& scenario, const std::vector<Member>& members, control::Method method);
  std::vector<VehicleCommand> Decide(int k, const std::vector<VehicleObservation>& observed, Network& network) override;
  std::vector<Message> Sent() const override { return mail_.all_sent(); }
  void Receive(const std::vector<Arrival>& arrivals) override { mail_.Receive(arrivals); }

 private:
  // What a follower knows of another vehicle at step k.
  struct Beacon {
    int sent_step{kInitialKnowledgeSentStep};
    double speed_mps{};
    double accel_mps2{};
  };
  Beacon BeaconOf(const Message& message, std::size_t sender, const std::vector<VehicleObservation>& observed) const;
  Beacon PredecessorBeacon(std::size_t i, const std::vector<VehicleObservation>& observed) const;
  Beacon LeaderBeacon(std::size_t i, const std::vector<VehicleObservation>& observed) const;
  double FollowerCommand(std::size_t i, const std::vector<VehicleObservation>& observed, const Beacon& predecessor,
                         const Beacon& leader) const;

  const Scenario& scenario_;
  const std::vector<Member>& members_;
  const control::MethodSpec& method_;
  PlatoonMail mail_;                  // a member's last message: its beacon of the last step
  std::vector<double> last_command_;  // per member: u_{k-1}
  TrafficRules traffic_;              // leaders' inputs and followers' radar mode among SUMO's traffic
};

}  // namespace tandem::sim
