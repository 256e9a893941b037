#include "sim/net/cell_attachments.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/csv_writer.h"

namespace tandem::sim {
namespace {

network::HandoverConfig HandoverOf(const CellsConfig& cells) {
  return {cells.hysteresis_db, cells.time_to_trigger_steps, cells.interruption_steps};
}

// The cell is chosen by its signal, whether or not path loss scales the
// channel's success (docs/method.md 1.7).
network::PathLoss SignalCurve(const ChannelConfig& channel) {
  return {true, channel.path_loss.midpoint_m, channel.path_loss.width_m};
}

}  // namespace

CellAttachments::CellAttachments(const Scenario& scenario, const NetworkSetup& setup)
    : cells_(setup.base_station_positions, setup.reach, SignalCurve(scenario.network.channel),
             HandoverOf(*scenario.network.cells)),
      horizon_steps_(setup.config.horizon_steps),
      step_length_s_(scenario.step_length_s),
      vehicles_(setup.vehicle_ids.size()),
      interruption_steps_(scenario.network.cells->interruption_steps) {}

std::vector<std::vector<network::NodePosition>> CellAttachments::Ahead(int k,
                                                                       const std::vector<VehicleObservation>& observed,
                                                                       const std::vector<Message>& last_sent) const {
  std::vector<std::vector<network::NodePosition>> ahead(static_cast<std::size_t>(horizon_steps_));
  for (std::size_t v = 0; v < observed.size(); ++v) {
    const VehicleObservation& o = observed[v];
    // SUMO's angle: 0 is north, clockwise.
    const double heading = o.angle_deg * std::numbers::pi / 180.0;
    double speed = o.speed_mps;
    double along = 0.0;
    for (int t = 0; t < horizon_steps_; ++t) {
      ahead[static_cast<std::size_t>(t)].push_back(
          {o.x_m + std::sin(heading) * along, o.y_m + std::cos(heading) * along});
      double accel = 0.0;
      if (v < last_sent.size()) {
        if (const auto entry = EntryAt(last_sent[v], k + t)) accel = entry->input_mps2;
      }
      const double next = std::max(0.0, speed + accel * step_length_s_);
      along += 0.5 * (speed + next) * step_length_s_;
      speed = next;
    }
  }
  return ahead;
}

network::LinkAvailability CellAttachments::Plan(int k, const std::vector<VehicleObservation>& observed,
                                                const std::vector<Message>& last_sent,
                                                const network::Topology& topology) {
  std::vector<network::NodePosition> now;
  for (const VehicleObservation& o : observed) now.push_back({o.x_m, o.y_m});
  for (const network::Handover& h : cells_.Update(k, now)) handovers_.push_back(h);
  // Every vehicle with a station in reach attaches at the first step
  // (ServingCells::Update), and only then.
  if (k == 0) {
    for (std::size_t v = 0; v < cells_.attachments().size(); ++v) {
      const int serving = cells_.attachments()[v].serving;
      if (serving >= 0) first_attachments_.push_back({k, static_cast<int>(v), -1, serving});
    }
  }
  const std::vector<std::vector<int>> serving = cells_.Forecast(k, Ahead(k, observed, last_sent));
  // The load of each cell now (cells.csv): a row per cell and step, not per vehicle.
  std::vector<CellLoad> load(cells_.stations().size());
  for (const network::CellAttachment& a : cells_.attachments()) {
    if (a.serving < 0) continue;
    const bool down = a.interrupted(k);
    ++(down ? load[static_cast<std::size_t>(a.serving)].interrupted
            : load[static_cast<std::size_t>(a.serving)].attached);
    interrupted_vehicle_steps_ += down ? 1 : 0;
  }
  loads_.push_back(std::move(load));
  return network::AvailabilityAhead(topology, serving);
}

void CellAttachments::WriteFiles(const std::filesystem::path& out_dir, const network::Topology& topology) const {
  auto station = [&](int b) {
    return b < 0 ? std::string() : topology.nodes()[vehicles_ + static_cast<std::size_t>(b)].id;
  };
  // Each vehicle's first attachment (an empty `from`), then the handovers,
  // in order of step: the serving cell of every vehicle at every step.
  std::vector<network::Handover> rows = first_attachments_;
  rows.insert(rows.end(), handovers_.begin(), handovers_.end());
  std::stable_sort(rows.begin(), rows.end(),
                   [](const network::Handover& a, const network::Handover& b) { return a.step < b.step; });
  CsvWriter handovers(out_dir / "handovers.csv", {"step", "vehicle", "from", "to"});
  for (const network::Handover& h : rows) {
    handovers.Write(CsvWriter::Row()
                        .Add(h.step)
                        .Add(topology.nodes()[static_cast<std::size_t>(h.vehicle)].id)
                        .Add(station(h.from))
                        .Add(station(h.to)));
  }
  // The load of each cell over time: the vehicles it serves, and those
  // handed over to it whose radio is still down.
  const std::size_t stations = cells_.stations().size();
  CsvWriter cells(out_dir / "cells.csv", {"step", "cell", "attached", "interrupted"});
  for (std::size_t k = 0; k < loads_.size(); ++k) {
    for (std::size_t b = 0; b < stations; ++b) {
      cells.Write(CsvWriter::Row()
                      .Add(static_cast<int>(k))
                      .Add(station(static_cast<int>(b)))
                      .Add(loads_[k][b].attached)
                      .Add(loads_[k][b].interrupted));
    }
  }
}

nlohmann::ordered_json CellAttachments::Summary() const {
  return {{"cells", cells_.stations().size()},
          {"handovers", handovers_.size()},
          {"interruption_steps", interruption_steps_},
          {"interrupted_vehicle_steps", interrupted_vehicle_steps_}};
}

}  // namespace tandem::sim
