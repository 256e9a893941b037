#pragma once

#include <vector>

#include "control/mailbox.h"
#include "core/message.h"
#include "sim/parts/network.h"
#include "sim/parts/platoon_members.h"

namespace tandem::sim {

// The messages of a platoon's controllers: what each member sent last, and
// what each follower's network delivered from its predecessor and from its
// leader. Each mailbox starts with its sender's common initial knowledge.
class PlatoonMail {
 public:
  // `initial`: every member's common initial knowledge, in member order.
  PlatoonMail(const std::vector<Member>& members, std::vector<Message> initial);

  const Message& last_sent(std::size_t member) const { return last_sent_[member]; }
  const std::vector<Message>& all_sent() const { return last_sent_; }
  void Sent(std::size_t member, Message message) { last_sent_[member] = std::move(message); }
  // What a member holds from its predecessor (a leader: from itself, never read).
  const control::Mailbox& mailbox(std::size_t member) const { return mailboxes_[member]; }
  // What a member holds from its platoon's leader directly (not relayed).
  const control::Mailbox& leader_mailbox(std::size_t member) const { return leader_mailboxes_[member]; }

  // Arrivals from anyone but the member's predecessor or leader are dropped.
  void Receive(const std::vector<Arrival>& arrivals);
  // Every mailbox lets go of what no question about a step from `step` on
  // needs (Mailbox::ForgetBefore).
  void ForgetBefore(int step);

 private:
  const std::vector<Member>& members_;
  std::vector<Message> last_sent_;
  std::vector<control::Mailbox> mailboxes_;
  std::vector<control::Mailbox> leader_mailboxes_;
};

}  // namespace tandem::sim
