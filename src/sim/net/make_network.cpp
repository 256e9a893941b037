#include "sim/net/make_network.h"

#include "sim/net/ideal_network.h"
#include "sim/net/network_setup.h"
#include "sim/net/rpnc_cell.h"
#include "sim/net/same_step_link.h"

namespace tandem::sim {

std::unique_ptr<Network> MakeNetwork(control::NetworkKind kind, const Scenario& scenario,
                                     const std::vector<Member>& members) {
  switch (kind) {
    case control::NetworkKind::kCell: return std::make_unique<RpncCell>(scenario, BuildNetworkSetup(scenario), members);
    case control::NetworkKind::kCellAndSameStepLink:
      return std::make_unique<SameStepLink>(members,
                                            std::make_unique<RpncCell>(scenario, BuildNetworkSetup(scenario), members));
    case control::NetworkKind::kIdeal: return std::make_unique<IdealNetwork>(members);
    case control::NetworkKind::kSameStepLink: return std::make_unique<SameStepLink>(members);
  }
  throw std::logic_error("MakeNetwork: a network kind without a case");
}

}  // namespace tandem::sim
