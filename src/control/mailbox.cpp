#include "control/mailbox.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>

namespace tandem::control {

Message CommonInitialKnowledge(double initial_position_m, double initial_speed_mps, int horizon_steps,
                               double step_length_s) {
  const auto h = static_cast<std::size_t>(horizon_steps);
  // Its state one step before step 0, so that cruising brings it to the
  // initial state at step 0.
  return {kInitialKnowledgeSentStep,   initial_position_m - initial_speed_mps * step_length_s,
          initial_speed_mps,           std::vector<double>(h, 0.0),
          std::vector<double>(h, 0.0), std::nullopt};
}

Mailbox::Mailbox(Message initial) {
  if (initial.sent_step != kInitialKnowledgeSentStep) {
    throw std::invalid_argument("mailbox: expected the common initial knowledge (sent at " +
                                std::to_string(kInitialKnowledgeSentStep) + "), got a message sent at " +
                                std::to_string(initial.sent_step));
  }
  held_.emplace(initial.sent_step, std::move(initial));
}

void Mailbox::Receive(const Message& message) { held_.insert_or_assign(message.sent_step, message); }

void Mailbox::ForgetBefore(int step) {
  const auto kept = std::prev(held_.upper_bound(std::max(step, kInitialKnowledgeSentStep)));
  held_.erase(held_.begin(), kept);
}

const Message& Mailbox::NewestSentBy(int step) const {
  const auto it = held_.upper_bound(std::max(step, kInitialKnowledgeSentStep));
  return std::prev(it)->second;
}

}  // namespace tandem::control
