#include "sim/net/make_network.h"

#include "sim/net/ideal_network.h"
#include "sim/net/network_setup.h"
#include "sim/net/rpnc_cell.h"
#include "sim/net/same_step_link.h"

namespace tandem::sim {
namespace {

// The scenario's cell, with what codesign asks of R-PNC (docs/method.md 2.6a):
// the likely delays, and path deadlines unless switched off.
NetworkSetup SetupFor(const control::MethodSpec& method, const Scenario& scenario, int solve_threads) {
  NetworkSetup setup = BuildNetworkSetup(scenario);
  setup.config.solve_threads = solve_threads;
  switch (method.commitment) {
    case control::Commitment::kNone:
    case control::Commitment::kReliable: break;
    case control::Commitment::kCodesign: {
      const CodesignConfig& codesign = scenario.control.codesign;
      setup.config.likely_quantile = codesign.likely_quantile;
      if (codesign.path_deadlines) setup.config.reliability_split = network::ReliabilitySplit::kPath;
      break;
    }
  }
  return setup;
}

}  // namespace

std::unique_ptr<Network> MakeNetwork(const control::MethodSpec& method, const Scenario& scenario,
                                     const std::vector<Member>& members, int solve_threads,
                                     const std::optional<std::filesystem::path>& stream_dir) {
  switch (method.network) {
    case control::NetworkKind::kCell:
      return std::make_unique<RpncCell>(scenario, SetupFor(method, scenario, solve_threads), members, stream_dir);
    case control::NetworkKind::kCellAndSameStepLink:
      return std::make_unique<SameStepLink>(
          members,
          std::make_unique<RpncCell>(scenario, SetupFor(method, scenario, solve_threads), members, stream_dir));
    case control::NetworkKind::kIdeal: return std::make_unique<IdealNetwork>(members);
    case control::NetworkKind::kSameStepLink: return std::make_unique<SameStepLink>(members);
  }
  throw std::logic_error("MakeNetwork: a network kind without a case");
}

}  // namespace tandem::sim
