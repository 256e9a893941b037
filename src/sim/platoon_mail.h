#pragma once

#include <vector>

#include "control/mailbox.h"
#include "core/message.h"
#include "network/rpnc.h"
#include "scenario/scenario.h"
#include "sim/platoon_members.h"

namespace tandem::sim {

// The messages of a platoon's controllers: what each member sent last, and
// what each follower's packets delivered from its predecessor. A member's
// mailbox starts with its predecessor's common initial knowledge.
class PlatoonMail {
 public:
  // `initial`: every member's common initial knowledge, in member order.
  PlatoonMail(const Scenario& scenario, const std::vector<Member>& members, std::vector<Message> initial);

  const Message& last_sent(std::size_t member) const { return last_sent_[member]; }
  void Sent(std::size_t member, Message message) { last_sent_[member] = std::move(message); }
  const control::Mailbox& mailbox(std::size_t member) const { return mailboxes_[member]; }
  // An ideal link: the message reaches the member's mailbox at once.
  void Hand(std::size_t member, const Message& message) { mailboxes_[member].Receive(message); }

  // Each flow's sender's last message, by flow, for the packets of this step.
  std::vector<Message> Outbox() const;
  void Receive(const std::vector<network::Delivery>& deliveries);

 private:
  const std::vector<Member>& members_;
  std::vector<Message> last_sent_;
  std::vector<control::Mailbox> mailboxes_;
  std::vector<int> flow_senders_;  // per flow: the member that sends it
};

}  // namespace tandem::sim
