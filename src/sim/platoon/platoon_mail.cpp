#include "sim/platoon/platoon_mail.h"

namespace tandem::sim {

PlatoonMail::PlatoonMail(const std::vector<Member>& members, std::vector<Message> initial)
    : members_(members), last_sent_(std::move(initial)) {
  for (const Member& m : members) {
    mailboxes_.emplace_back(last_sent_[m.predecessor.value_or(m.leader)]);
    leader_mailboxes_.emplace_back(last_sent_[m.leader]);
  }
}

void PlatoonMail::Receive(const std::vector<Arrival>& arrivals) {
  for (const Arrival& arrival : arrivals) {
    const Member& m = members_[arrival.receiver];
    if (m.predecessor == arrival.sender) mailboxes_[arrival.receiver].Receive(arrival.message);
    if (!m.is_leader() && m.leader == arrival.sender) leader_mailboxes_[arrival.receiver].Receive(arrival.message);
  }
}

void PlatoonMail::ForgetBefore(int step) {
  for (control::Mailbox& mailbox : mailboxes_) mailbox.ForgetBefore(step);
  for (control::Mailbox& mailbox : leader_mailboxes_) mailbox.ForgetBefore(step);
}

}  // namespace tandem::sim
