#include "network/publish.h"

#include <algorithm>
#include <utility>

namespace tandem::network {
namespace {

// (sent step, arrival step) of every packet of flow f whose arrival the
// network counts on: active promises, planned future packets, and pinned
// and forced packets within the horizon.
std::vector<std::pair<int, int>> KnownArrivals(const RpncState& state, const RpncConfig& config, int k, int f) {
  const FlowConfig& flow = config.flows[static_cast<std::size_t>(f)];
  std::vector<std::pair<int, int>> known;
  for (int id : state.active) {
    const PacketRecord& record = state.packet(id);
    if (record.flow == f && record.holds_active_promise())
      known.push_back({record.sent_step, *record.current_promise_step});
  }
  const auto& future = state.planned_future[static_cast<std::size_t>(f)];
  known.insert(known.end(), future.begin(), future.end());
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

}  // namespace

void PublishPredictions(RpncState& state, const RpncConfig& config, int k) {
  const int horizon = config.horizon_steps;
  for (std::size_t f = 0; f < config.flows.size(); ++f) {
    const auto known = KnownArrivals(state, config, k, static_cast<int>(f));
    DelayPrediction& prediction = state.predictions[f];
    prediction.tau_steps.reset();
    for (const auto& [sent, arrival] : known) {
      if (sent == k) prediction.tau_steps = arrival - k;
    }
    prediction.age_steps.assign(static_cast<std::size_t>(horizon), 0);
    const int held = state.held_sent_step(static_cast<int>(f));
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
