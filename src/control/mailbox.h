#pragma once

#include <map>

#include "core/message.h"

namespace tandem::control {

// The common initial knowledge of a vehicle (docs/method.md 2.3): every
// receiver knows it before any packet arrives. It says the vehicle cruises
// from its initial state with no input planned and none allowed (every box
// 0) until it expires, as a message sent at kInitialKnowledgeSentStep.
Message CommonInitialKnowledge(double initial_position_m, double initial_speed_mps, int horizon_steps,
                               double step_length_s);

// What a receiver holds from one sender: the common initial knowledge, and
// exactly the messages that its packets delivered, by sending step. A
// receiver may plan with an old message for as long as nothing newer has
// reached it, and never sees one that has not.
class Mailbox {
 public:
  explicit Mailbox(Message initial);

  void Receive(const Message& message);
  const Message& Newest() const { return held_.rbegin()->second; }
  // The newest message sent at or before `step`; the initial knowledge if
  // nothing that old has been delivered.
  const Message& NewestSentBy(int step) const;
  // Lets go of every message older than NewestSentBy(step): a receiver that
  // will never ask about steps before `step` holds the same answers, and a
  // long run's memory stays flat.
  void ForgetBefore(int step);

 private:
  std::map<int, Message> held_;  // sending step -> message
};

}  // namespace tandem::control
