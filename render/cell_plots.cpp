// A corridor's cells over the run (docs/outputs.md: handovers.csv,
// cells.csv): the load of each cell, and the handovers on a distance-time
// diagram.
#include <algorithm>
#include <map>
#include <set>

#include "render/chart.h"
#include "render/plots.h"

namespace tandem::render {
namespace {

// The cells in the scenario's order (bs1, bs2, ..., bs10, not as text sorts).
template <typename Value>
std::vector<std::pair<std::string, Value>> InCellOrder(const std::map<std::string, Value>& by_name,
                                                       const std::map<std::string, std::size_t>& index) {
  std::vector<std::pair<std::string, Value>> ordered(by_name.begin(), by_name.end());
  std::sort(ordered.begin(), ordered.end(), [&](const auto& a, const auto& b) {
    const auto ia = index.find(a.first), ib = index.find(b.first);
    return (ia == index.end() ? index.size() : ia->second) < (ib == index.end() ? index.size() : ib->second);
  });
  return ordered;
}

// The index of each base station, for its colour.
std::map<std::string, std::size_t> CellIndex(const RunData& run) {
  std::map<std::string, std::size_t> index;
  for (const BaseStationPosition& bs : run.base_stations) index.emplace(bs.id, index.size());
  for (const CellLoadRow& row : run.cell_loads) index.emplace(row.cell, index.size());
  return index;
}

// The radio hops under way per cell and step: a hop counts at each step it
// attempts, in the cell at its station end; the backhaul does not count.
std::map<std::string, std::vector<double>> RadioHopsPerCell(const RunData& run,
                                                            const std::map<std::string, std::size_t>& cells) {
  std::map<std::string, std::vector<double>> load;
  for (const auto& [cell, i] : cells) load[cell].assign(static_cast<std::size_t>(std::max(run.steps, 1)), 0.0);
  for (const HopRow& hop : run.hops) {
    const auto arrow = hop.link.find("->");
    const std::string from = hop.link.substr(0, arrow);
    const std::string to = hop.link.substr(arrow + 2);
    const bool from_cell = cells.count(from) == 1;
    const bool to_cell = cells.count(to) == 1;
    if (from_cell == to_cell) continue;
    std::vector<double>& row = load[from_cell ? from : to];
    for (int k = hop.start_step; k < hop.start_step + hop.attempts && k < static_cast<int>(row.size()); ++k)
      row[static_cast<std::size_t>(k)] += 1.0;
  }
  return load;
}

}  // namespace

std::optional<Canvas> PlotCellLoad(const RunData& run) {
  if (run.cell_loads.empty()) return std::nullopt;
  const std::map<std::string, std::size_t> cells = CellIndex(run);
  Canvas canvas = NewCanvas();
  DrawHeading(canvas, "Load per cell (" + run.scenario + ", " + run.method + ")");
  std::map<std::string, Series> attached;
  for (const auto& [cell, i] : cells) attached[cell] = {cell, PaletteColor(i), {}, {}};
  for (const CellLoadRow& row : run.cell_loads) {
    Series& s = attached[row.cell];
    s.x.push_back(row.step * run.step_length_s);
    s.y.push_back(row.attached + row.interrupted);
    s.steps = true;
  }
  std::vector<Series> legend;
  Panel vehicles;
  vehicles.title = "vehicles served";
  vehicles.x_label = "time [s]";
  vehicles.y_label = "vehicles";
  vehicles.legend = false;
  for (auto& [cell, s] : InCellOrder(attached, cells)) {
    legend.push_back(s);
    vehicles.series.push_back(std::move(s));
  }
  Panel hops;
  hops.title = "radio hops attempting (uplinks and downlinks)";
  hops.x_label = "time [s]";
  hops.y_label = "hops per step";
  hops.legend = false;
  for (const auto& [cell, row] : InCellOrder(RadioHopsPerCell(run, cells), cells)) {
    Series s{cell, PaletteColor(cells.at(cell)), {}, {}};
    s.steps = true;
    s.thickness = 1;
    for (std::size_t k = 0; k < row.size(); ++k) {
      s.x.push_back(static_cast<double>(k) * run.step_length_s);
      s.y.push_back(row[k]);
    }
    hops.series.push_back(std::move(s));
  }
  DrawFigureLegend(canvas, legend);
  const std::vector<cv::Rect> grid = GridBelowLegend(canvas, 2, 1);
  vehicles.area = grid[0];
  hops.area = grid[1];
  DrawPanel(canvas, vehicles);
  DrawPanel(canvas, hops);
  return canvas;
}

std::optional<Canvas> PlotHandovers(const RunData& run) {
  if (run.attachments.empty()) return std::nullopt;
  const std::map<std::string, std::size_t> cells = CellIndex(run);
  std::map<std::string, const VehicleTrace*> trace_of;
  for (const VehicleTrace& t : run.vehicles) trace_of[t.id] = &t;
  Canvas canvas = NewCanvas();
  DrawHeading(canvas, "Handovers on the road (" + run.scenario + ", " + run.method + ")");
  Panel panel;
  panel.x_label = "time [s]";
  panel.y_label = "position along the route [km]";
  panel.legend = false;
  // Every vehicle's path, thin and grey, under the events.
  for (const VehicleTrace& t : run.vehicles) {
    Series path{"", {190, 190, 190}, {}, {}};
    path.thickness = 1;
    for (std::size_t k = 0; k < t.position_m.size(); ++k) {
      path.x.push_back(t.time_s[k]);
      path.y.push_back(t.position_m[k] / 1000.0);
    }
    panel.series.push_back(std::move(path));
  }
  std::map<std::string, Series> to_cell;
  for (const AttachmentRow& row : run.attachments) {
    if (row.from.empty()) continue;
    const auto found = trace_of.find(row.vehicle);
    if (found == trace_of.end() || static_cast<std::size_t>(row.step) >= found->second->position_m.size()) continue;
    auto [it, fresh] = to_cell.try_emplace(row.to);
    Series& s = it->second;
    if (fresh) s = {"handover to " + row.to, PaletteColor(cells.count(row.to) ? cells.at(row.to) : 0), {}, {}, true};
    s.x.push_back(found->second->time_s[static_cast<std::size_t>(row.step)]);
    s.y.push_back(found->second->position_m[static_cast<std::size_t>(row.step)] / 1000.0);
  }
  std::vector<Series> legend;
  for (auto& [cell, s] : InCellOrder(to_cell, cells)) {
    legend.push_back(s);
    panel.series.push_back(std::move(s));
  }
  panel.title = std::to_string(run.vehicles.size()) + " vehicles; a dot where one hands over, coloured by its new cell";
  DrawFigureLegend(canvas, legend);
  panel.area = GridBelowLegend(canvas, 1, 1).front();
  DrawPanel(canvas, panel);
  return canvas;
}

}  // namespace tandem::render
