#pragma once

#include <optional>
#include <vector>

#include "control/dmpc.h"
#include "core/message.h"
#include "network/rpnc.h"
#include "sim/plant.h"

namespace tandem::sim {

// What a DMPC vehicle decided at one step, with what it used.
struct DmpcTrace {
  control::DmpcDecision decision;
  int info_age_used{};            // k minus the sending step of the message it used; 0 for a leader
  int newest_age{};               // k minus the sending step of the newest message it holds
  int predicted_age_head{};       // d_{k+1} it planned with
  int tau_out_steps{};            // predicted delay of its own message
  bool prediction_failed{false};  // it held older information than the method counts on
};

// One vehicle's command at one step.
struct VehicleCommand {
  double input_mps2{};
  std::optional<DmpcTrace> dmpc;      // the DMPC methods only
  std::optional<int> info_age_used;   // a follower's: k minus the sending step of what it used
  std::optional<int> newest_age;      // a follower's: k minus the sending step of the newest it holds
};

// Every platoon member's controller, run in platoon order each step. They
// see the plant's observations, the network's published predictions (none
// without a network), and what their mailboxes hold.
class Controllers {
 public:
  virtual ~Controllers() = default;
  virtual std::vector<VehicleCommand> Decide(int k, const std::vector<VehicleObservation>& observed,
                                             const std::vector<DelayPrediction>* predictions) = 0;
  // The message each flow's sender hands to the packet it sends at k, by
  // flow; empty if the controllers send nothing over the network.
  virtual std::vector<Message> Outbox() const = 0;
  // Packets the network delivered at the end of step k: their receivers hold
  // them from k + 1 on.
  virtual void Receive(const std::vector<network::Delivery>& deliveries) = 0;
};

}  // namespace tandem::sim
