#pragma once

#include <optional>
#include <vector>

// The vocabulary the two realms share without including each other: the
// message a vehicle sends (control writes it, the network carries it as its
// packets' payload) and the delay prediction the network publishes (the
// network writes it, control reads it). docs/method.md 1.6 and 2.2.
namespace tandem {

// Every receiver starts out knowing every vehicle's initial state, with no
// input planned and none allowed. That common initial knowledge is treated
// as a message sent at this step, before the run's first step 0
// (docs/method.md 2.3): a receiver that has had no delivery yet holds
// information of age k + 1 at step k.
constexpr int kInitialKnowledgeSentStep = -1;

// The platoon leader's beacon as a CACC follower last heard it: relayed down
// the platoon in each vehicle's message, since the flows run from
// predecessor to follower (docs/method.md 2.6).
struct LeaderBeacon {
  int sent_step{kInitialKnowledgeSentStep};
  double speed_mps{};
  double accel_mps2{};
};

// What vehicle j sends at step k (docs/method.md 2.2): its state, its nominal
// input plan for k..k+H-1 (the first entry is what it applies now) and the
// half-widths of the boxes it promises around them (box[0] = 0). A CACC
// vehicle sends its speed and desired acceleration (plan[0]) the same way,
// and the leader beacon it holds.
struct Message {
  int sent_step{kInitialKnowledgeSentStep};
  double position_m{};
  double speed_mps{};
  std::vector<double> plan;
  std::vector<double> box;
  std::optional<LeaderBeacon> leader;  // CACC only
};

// What a message says of one step: the input planned for it and the
// half-width of the box promised around that input.
struct PlannedEntry {
  double input_mps2{};
  double half_width_mps2{};
};

// The entry of `message` for `step`; nothing where its plan does not reach
// (before it was sent, or beyond its horizon).
inline std::optional<PlannedEntry> EntryAt(const Message& message, int step) {
  const long index = static_cast<long>(step) - message.sent_step;
  if (index < 0 || index >= static_cast<long>(message.plan.size()) || index >= static_cast<long>(message.box.size())) {
    return std::nullopt;
  }
  const auto i = static_cast<std::size_t>(index);
  return PlannedEntry{message.plan[i], message.box[i]};
}

// What the network tells a flow's two ends at step k (docs/method.md 1.6).
struct DelayPrediction {
  // tau_k: the predicted delay of the packet the origin sends at k; nothing
  // if it is not planned to arrive within the horizon.
  std::optional<int> tau_steps;
  // d_{k+l}, l = 0..H_net-1: the predicted age of the newest information of
  // the origin that the destination holds at step k + l.
  std::vector<int> age_steps;
  // The likely delay of that packet (docs/method.md 1.6a, Tandem's
  // extension): the step by which it arrives with RpncConfig's
  // likely_quantile; published only where asked for.
  std::optional<int> likely_tau_steps;
};

}  // namespace tandem
