#include "network/publish.h"

#include <algorithm>
#include <map>
#include <utility>

namespace tandem::network {
namespace {

using FlowSent = std::pair<int, int>;

using GroupUse = std::vector<std::vector<int>>;      // [group][relative step]
using UsableMasks = std::vector<std::vector<bool>>;  // [hop][relative step]

// Adds a hop's reservation, [start, start + steps) in absolute steps, to the
// use of its link's groups over the horizon from k.
void Reserve(GroupUse& use, const Topology& topology, int link, int start, int steps, int k) {
  for (int g : topology.links()[static_cast<std::size_t>(link)].groups) {
    auto& row = use[static_cast<std::size_t>(g)];
    for (int t = std::max(start, k); t < start + steps && t - k < static_cast<int>(row.size()); ++t) {
      ++row[static_cast<std::size_t>(t - k)];
    }
  }
}

// What the last solve planned and what is under way, per group and step.
GroupUse PlannedUse(const RpncState& state, const Topology& topology, const RpncConfig& config, int k) {
  GroupUse use(topology.groups().size(), std::vector<int>(static_cast<std::size_t>(config.horizon_steps), 0));
  for (const auto& [key, planned] : state.committed) {
    for (const PlannedHop& hop : planned) Reserve(use, topology, hop.link, hop.start_step, hop.reps, k);
  }
  // Hops started at k are among the committed ones already.
  for (const InFlight& hop : state.in_flight) {
    if (hop.start_step < k) Reserve(use, topology, hop.link, hop.start_step, hop.reserved_steps, k);
  }
  return use;
}

// Where each hop of `hops` may attempt: in its own reservation, or where the
// plan leaves its groups room (docs/method.md 1.6a). The hops of its own
// flow's newer packets leave room too: a newer packet delivered in that slot
// keeps this packet's promise (information at least as new, 1.5); older
// packets and other flows keep their slots.
UsableMasks UsableSteps(const FlowSent& packet, const std::vector<PlannedHop>& hops, const GroupUse& use,
                        const RpncState& state, const Topology& topology, int k, int horizon) {
  // The use of the groups these hops occupy, less this packet's and its
  // flow's newer packets' (the map is ordered by flow, then sending step).
  std::map<int, std::vector<int>> others;
  for (const PlannedHop& hop : hops) {
    for (int g : topology.links()[static_cast<std::size_t>(hop.link)].groups)
      others.emplace(g, use[static_cast<std::size_t>(g)]);
  }
  const auto last = state.committed.lower_bound({packet.first + 1, kInitialKnowledgeSentStep});
  for (auto it = state.committed.lower_bound(packet); it != last; ++it) {
    for (const PlannedHop& hop : it->second) {
      for (int g : topology.links()[static_cast<std::size_t>(hop.link)].groups) {
        const auto row = others.find(g);
        if (row == others.end()) continue;
        for (int t = std::max(hop.start_step, k); t < hop.start_step + hop.reps && t - k < horizon; ++t) {
          --row->second[static_cast<std::size_t>(t - k)];
        }
      }
    }
  }
  UsableMasks usable;
  for (const PlannedHop& hop : hops) {
    std::vector<bool> mask(static_cast<std::size_t>(horizon), true);
    for (int t = 0; t < horizon; ++t) {
      const bool own = k + t >= hop.start_step && k + t < hop.start_step + hop.reps;
      if (own) continue;
      for (int g : topology.links()[static_cast<std::size_t>(hop.link)].groups) {
        if (others.at(g)[static_cast<std::size_t>(t)] >= topology.groups()[static_cast<std::size_t>(g)].capacity)
          mask[static_cast<std::size_t>(t)] = false;
      }
    }
    usable.push_back(std::move(mask));
  }
  return usable;
}

// The arrival distribution of every packet sent at k or planned for later,
// along the hops the last solve committed for it (docs/method.md 1.6a). A
// deadline (with_room) lets a hop attempt only where the plan leaves room,
// and is needed for the planned packets too; the likely delay is needed for
// the packets sent now only, and counts on every slot: the reservations in
// its way are mostly freed by an early success.
std::map<FlowSent, std::vector<double>> PathCdfs(const RpncState& state, const Topology& topology,
                                                 const RpncConfig& config, int k,
                                                 const std::vector<LinkForecast>& links, bool with_room) {
  std::map<FlowSent, std::vector<double>> cdfs;
  const GroupUse use = with_room ? PlannedUse(state, topology, config, k) : GroupUse{};
  for (const auto& [key, planned] : state.committed) {
    if (key.second < k || (!with_room && key.second != k) || planned.empty()) continue;
    std::vector<PlannedHop> hops = planned;
    std::sort(hops.begin(), hops.end(),
              [](const PlannedHop& a, const PlannedHop& b) { return a.start_step < b.start_step; });
    std::vector<LinkForecast> path;
    for (const PlannedHop& hop : hops) path.push_back(links.at(static_cast<std::size_t>(hop.link)));
    cdfs[key] = PathArrivalCdf(
        path, hops.front().start_step - k, config.horizon_steps,
        with_room ? UsableSteps(key, hops, use, state, topology, k, config.horizon_steps) : UsableMasks{});
  }
  return cdfs;
}

// Under the path split, a packet's promise is the earlier of its schedule's
// arrival and its path deadline, while that deadline lies ahead; once it has
// passed undelivered (probability <= 1 - phi), the schedule's promise stands.
int PublishedArrival(const PacketRecord& record, int k) {
  const int promise = *record.current_promise_step;
  if (!record.path_deadline_step || *record.path_deadline_step <= k) return promise;
  return std::min(promise, *record.path_deadline_step);
}

// (sent step, arrival step) of every packet of flow f whose arrival the
// network counts on: active promises, planned future packets, and pinned
// and forced packets within the horizon.
std::vector<FlowSent> KnownArrivals(const RpncState& state, const RpncConfig& config, int k, int f,
                                    const std::map<FlowSent, std::vector<double>>& cdfs) {
  const FlowConfig& flow = config.flows[static_cast<std::size_t>(f)];
  const bool path = config.reliability_split == ReliabilitySplit::kPath;
  std::vector<FlowSent> known;
  for (int id : state.active) {
    const PacketRecord& record = state.packet(id);
    if (record.flow == f && record.holds_active_promise())
      known.push_back({record.sent_step, PublishedArrival(record, k)});
  }
  for (auto [sent, arrival] : state.planned_future[static_cast<std::size_t>(f)]) {
    const auto cdf = cdfs.find({f, sent});
    if (path && cdf != cdfs.end()) {
      if (const auto deadline = ArrivalQuantile(cdf->second, config.phi)) arrival = std::min(arrival, k + *deadline);
    }
    known.push_back({sent, arrival});
  }
  for (int l = 1; l < config.horizon_steps; ++l) {
    const int sent = k + l;
    if (sent % flow.period_steps != 0) continue;
    if (flow.fixed_delay_steps) known.push_back({sent, sent + *flow.fixed_delay_steps});
    for (const ForcedDelayConfig& forced : config.forced_delays) {
      if (forced.flow == f && forced.sent_step == sent) known.push_back({sent, sent + forced.delay_steps});
    }
  }
  return known;
}

// Fixes the path deadline of each packet sent at k, before it is published.
void SetPathDeadlines(RpncState& state, const RpncConfig& config, int k,
                      const std::map<FlowSent, std::vector<double>>& cdfs) {
  for (int id : state.active) {
    PacketRecord& record = state.packet(id);
    if (record.sent_step != k || !record.holds_active_promise()) continue;
    const auto cdf = cdfs.find({record.flow, k});
    if (cdf == cdfs.end()) continue;
    if (const auto deadline = ArrivalQuantile(cdf->second, config.phi)) record.path_deadline_step = k + *deadline;
  }
}

// The likely delay of a packet the solve has not planned yet: over the best
// path from its origin, direct or through one base station, tried from now
// (docs/method.md 1.6a).
std::optional<int> LikelyOverAnyPath(const Topology& topology, const RpncConfig& config, const FlowConfig& flow,
                                     const std::vector<LinkForecast>& links) {
  std::optional<int> best;
  auto consider = [&](std::vector<LinkForecast> path) {
    const auto t = ArrivalQuantile(PathArrivalCdf(path, 0, config.horizon_steps), *config.likely_quantile);
    if (t && (!best || *t < *best)) best = t;
  };
  const auto& all = topology.links();
  std::vector<std::size_t> into_destination;  // downlinks from a base station
  for (std::size_t b = 0; b < all.size(); ++b) {
    if (all[b].to == flow.destination && IsBaseStation(topology, all[b].from)) into_destination.push_back(b);
  }
  for (std::size_t a = 0; a < all.size(); ++a) {
    if (all[a].from != flow.origin) continue;
    if (all[a].to == flow.destination) consider({links.at(a)});
    for (std::size_t b : into_destination) {
      if (all[b].from == all[a].to) consider({links.at(a), links.at(b)});
    }
  }
  return best;
}

std::optional<int> LikelyDelay(const Topology& topology, const RpncConfig& config, int k, int f,
                               const std::map<FlowSent, std::vector<double>>& cdfs,
                               const std::vector<LinkForecast>& links, const DelayPrediction& prediction) {
  const FlowConfig& flow = config.flows[static_cast<std::size_t>(f)];
  // A pinned or forced packet's delay is certain.
  if (flow.fixed_delay_steps || config.ForcedDelayOf(f, k)) return prediction.tau_steps;
  const auto cdf = cdfs.find({f, k});
  std::optional<int> likely = cdf != cdfs.end() ? ArrivalQuantile(cdf->second, *config.likely_quantile)
                                                : LikelyOverAnyPath(topology, config, flow, links);
  if (!likely) return prediction.tau_steps;
  return prediction.tau_steps ? std::min(*likely, *prediction.tau_steps) : *likely;
}

}  // namespace

void PublishPredictions(RpncState& state, const Topology& topology, const RpncConfig& config, int k,
                        const std::vector<LinkForecast>& links) {
  const int horizon = config.horizon_steps;
  const bool path = config.reliability_split == ReliabilitySplit::kPath;
  const std::map<FlowSent, std::vector<double>> none;
  const auto deadline_cdfs = path ? PathCdfs(state, topology, config, k, links, true) : none;
  const auto likely_cdfs = config.likely_quantile ? PathCdfs(state, topology, config, k, links, false) : none;
  if (path) SetPathDeadlines(state, config, k, deadline_cdfs);
  for (std::size_t f = 0; f < config.flows.size(); ++f) {
    const int flow = static_cast<int>(f);
    const auto known = KnownArrivals(state, config, k, flow, deadline_cdfs);
    DelayPrediction& prediction = state.predictions[f];
    prediction.tau_steps.reset();
    for (const auto& [sent, arrival] : known) {
      if (sent == k) prediction.tau_steps = arrival - k;
    }
    prediction.likely_tau_steps.reset();
    if (config.likely_quantile)
      prediction.likely_tau_steps = LikelyDelay(topology, config, k, flow, likely_cdfs, links, prediction);
    prediction.age_steps.assign(static_cast<std::size_t>(horizon), 0);
    const int held = state.held_sent_step(flow);
    for (int l = 0; l < horizon; ++l) {
      int newest = held;
      for (const auto& [sent, arrival] : known) {
        if (arrival <= k + l) newest = std::max(newest, sent);
      }
      prediction.age_steps[static_cast<std::size_t>(l)] = k + l - newest;
    }
  }
}

}  // namespace tandem::network
