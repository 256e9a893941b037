#include "sim/platoon_mail.h"

namespace tandem::sim {

PlatoonMail::PlatoonMail(const Scenario& scenario, const std::vector<Member>& members, std::vector<Message> initial)
    : members_(members), last_sent_(std::move(initial)) {
  for (const Member& m : members) {
    // A leader hears no one; its mailbox is never read.
    mailboxes_.emplace_back(last_sent_[static_cast<std::size_t>(m.is_leader() ? m.leader : m.predecessor)]);
  }
  for (const FlowSpec& flow : scenario.network.flows) {
    int sender = -1;
    for (std::size_t i = 0; i < members.size(); ++i) {
      if (members[i].spec->id == flow.from) sender = static_cast<int>(i);
    }
    flow_senders_.push_back(sender);
  }
}

std::vector<Message> PlatoonMail::Outbox() const {
  std::vector<Message> outbox;
  for (int sender : flow_senders_) outbox.push_back(sender >= 0 ? last_sent_[static_cast<std::size_t>(sender)] : Message{});
  return outbox;
}

void PlatoonMail::Receive(const std::vector<network::Delivery>& deliveries) {
  for (const network::Delivery& delivery : deliveries) {
    for (std::size_t i = 0; i < members_.size(); ++i) {
      if (members_[i].flow_in == delivery.flow) mailboxes_[i].Receive(delivery.payload);
    }
  }
}

}  // namespace tandem::sim
