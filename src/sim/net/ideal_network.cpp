#include "sim/net/ideal_network.h"

namespace tandem::sim {

std::vector<Arrival> IdealArrivals(const std::vector<Member>& members, std::size_t sender, const Message& message) {
  std::vector<Arrival> arrivals;
  for (std::size_t i = 0; i < members.size(); ++i) {
    const Member& m = members[i];
    if (m.is_leader()) continue;
    if (*m.predecessor == sender || m.leader == sender) arrivals.push_back({i, sender, message});
  }
  return arrivals;
}

std::vector<Arrival> IdealNetwork::Send(int, const std::vector<Message>& sent) {
  std::vector<Arrival> arrivals;
  for (std::size_t sender = 0; sender < sent.size(); ++sender) {
    for (Arrival& arrival : IdealArrivals(members_, sender, sent[sender])) arrivals.push_back(std::move(arrival));
  }
  return arrivals;
}

}  // namespace tandem::sim
