#include "network/serving_cells.h"

#include <cmath>
#include <stdexcept>

namespace tandem::network {

double ReceivedQualityDb(const PathLoss& curve, double distance_m) {
  // factor = 1 / (1 + e^x): log factor = -softplus(x), stable for any x.
  const double x = (distance_m - curve.midpoint_m) / curve.width_m;
  const double softplus = x > 0.0 ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x));
  return -10.0 / std::log(10.0) * softplus;
}

ServingCells::ServingCells(std::vector<NodePosition> stations, std::vector<std::vector<int>> reach, PathLoss curve,
                           HandoverConfig config)
    : stations_(std::move(stations)),
      reach_(std::move(reach)),
      curve_(curve),
      config_(config),
      attachments_(reach_.size()) {
  if (config_.time_to_trigger_steps < 1) throw std::invalid_argument("handover: expected a time-to-trigger >= 1");
  if (config_.interruption_steps < 0) throw std::invalid_argument("handover: expected an interruption >= 0");
  for (const auto& stations_in_reach : reach_) {
    for (int b : stations_in_reach) {
      if (b < 0 || static_cast<std::size_t>(b) >= stations_.size())
        throw std::invalid_argument("serving cells: a reach names an unknown station");
    }
  }
}

double ServingCells::Quality(std::size_t station, const NodePosition& position) const {
  const NodePosition& s = stations_[station];
  return ReceivedQualityDb(curve_, std::hypot(position.x_m - s.x_m, position.y_m - s.y_m));
}

bool ServingCells::StepVehicle(CellAttachment& a, std::size_t v, const NodePosition& position, int step) const {
  const std::vector<int>& reach = reach_[v];
  if (reach.empty()) return false;
  // The best station other than the serving one (any station before the first attachment).
  int best = -1;
  double best_quality = 0.0;
  for (int b : reach) {
    if (b == a.serving) continue;
    const double q = Quality(static_cast<std::size_t>(b), position);
    if (best < 0 || q > best_quality) {
      best = b;
      best_quality = q;
    }
  }
  if (a.serving < 0) {  // the first attachment: no trigger, no interruption
    a.serving = best;
    return false;
  }
  if (best < 0) return false;
  const bool better = best_quality > Quality(static_cast<std::size_t>(a.serving), position) + config_.hysteresis_db;
  if (!better) {
    a.candidate = -1;
    a.candidate_steps = 0;
    return false;
  }
  a.candidate_steps = a.candidate == best ? a.candidate_steps + 1 : 1;
  a.candidate = best;
  if (a.candidate_steps < config_.time_to_trigger_steps) return false;
  a.serving = best;
  a.candidate = -1;
  a.candidate_steps = 0;
  a.interrupted_until = step + config_.interruption_steps;
  return true;
}

std::vector<Handover> ServingCells::Update(int k, const std::vector<NodePosition>& vehicles) {
  if (vehicles.size() != attachments_.size())
    throw std::invalid_argument("serving cells: expected a position per vehicle");
  std::vector<Handover> handovers;
  for (std::size_t v = 0; v < vehicles.size(); ++v) {
    const int from = attachments_[v].serving;
    if (StepVehicle(attachments_[v], v, vehicles[v], k))
      handovers.push_back({k, static_cast<int>(v), from, attachments_[v].serving});
  }
  return handovers;
}

std::vector<std::vector<int>> ServingCells::Forecast(int k,
                                                     const std::vector<std::vector<NodePosition>>& predicted) const {
  std::vector<std::vector<int>> cells(attachments_.size(), std::vector<int>(predicted.size(), -1));
  for (std::size_t v = 0; v < attachments_.size(); ++v) {
    CellAttachment a = attachments_[v];
    for (std::size_t t = 0; t < predicted.size(); ++t) {
      const int step = k + static_cast<int>(t);
      if (t > 0) StepVehicle(a, v, predicted[t].at(v), step);
      cells[v][t] = a.interrupted(step) ? -1 : a.serving;
    }
  }
  return cells;
}

LinkAvailability AvailabilityAhead(const Topology& topology, const std::vector<std::vector<int>>& serving) {
  const int vehicles = static_cast<int>(serving.size());
  const std::size_t horizon = serving.empty() ? 0 : serving.front().size();
  LinkAvailability availability;
  availability.reserve(topology.links().size());
  for (const Link& link : topology.links()) {
    const bool up = link.from < vehicles;
    const bool down = link.to < vehicles;
    if (link.wired() || up == down) {
      availability.emplace_back(horizon, true);
      continue;
    }
    const int station = (up ? link.to : link.from) - vehicles;
    std::vector<bool> row;
    row.reserve(horizon);
    for (int cell : serving[static_cast<std::size_t>(up ? link.from : link.to)]) row.push_back(cell == station);
    availability.push_back(std::move(row));
  }
  return availability;
}

}  // namespace tandem::network
