#pragma once

#include <optional>
#include <vector>

#include "control/dmpc.h"
#include "core/message.h"
#include "sim/parts/network.h"
#include "sim/parts/plant.h"

namespace tandem::sim {

// A leader's reference where traffic moved it (docs/method.md 2.8): what
// it tracked at this step, and what J1 measures it against.
struct TrafficReference {
  double position_m{};
  double speed_mps{};
  double input_mps2{};
};

// What a DMPC vehicle decided at one step, with what it used.
struct DmpcTrace {
  control::DmpcDecision decision;
  int info_age_used{};            // k minus the sending step of the message it used; 0 for a leader
  int newest_age{};               // k minus the sending step of the newest message it holds
  int predicted_age_head{};       // d_{k+1} it planned with
  int tau_out_steps{};            // predicted delay of its own message
  bool prediction_failed{false};  // it held older information than the method counts on
  bool traffic_capped{false};     // a leader whose reference traffic lowered (docs/method.md 2.8)
  bool safety_braked{false};      // a follower whose safety brake lowered its input (docs/method.md 2.6b)
  std::optional<TrafficReference> traffic_reference;  // a leader's, where traffic moved its reference
};

// One vehicle's command at one step.
struct VehicleCommand {
  double input_mps2{};
  std::optional<DmpcTrace> dmpc;                      // the DMPC methods only
  std::optional<int> info_age_used;                   // a follower's: k minus the sending step of what it used
  std::optional<int> newest_age;                      // a follower's: k minus the sending step of the newest it holds
  bool traffic_capped{false};                         // a leader whose reference traffic lowered (docs/method.md 2.8)
  std::optional<TrafficReference> traffic_reference;  // a leader's, where traffic moved its reference
};

// Every platoon member's controller, run in platoon order each step. They
// see the plant's observations, the network's published predictions, and
// what their mailboxes hold; a message that a same-step link carries is
// handed to the network as its sender decides (Network::Hand).
class Controllers {
 public:
  virtual ~Controllers() = default;
  virtual std::vector<VehicleCommand> Decide(int k, const std::vector<VehicleObservation>& observed,
                                             Network& network) = 0;
  // Each member's message of step k, in member order, for Network::Send;
  // empty if the controllers send nothing.
  virtual std::vector<Message> Sent() const = 0;
  // What the network delivered at the end of step k: the receivers hold it
  // from k + 1 on.
  virtual void Receive(const std::vector<Arrival>& arrivals) = 0;
};

}  // namespace tandem::sim
