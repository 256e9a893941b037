#include "scenario/cells_section.h"

#include "scenario/scenario_loader.h"

namespace tandem::scenario_detail {
namespace {

CellsConfig ReadCells(MapReader& reader) {
  CellsConfig cells;
  cells.hysteresis_db = reader.Number("hysteresis_db", cells.hysteresis_db);
  reader.Check(cells.hysteresis_db >= 0.0, "hysteresis_db", "a hysteresis >= 0 dB");
  cells.time_to_trigger_steps = reader.Integer("time_to_trigger_steps", cells.time_to_trigger_steps);
  reader.Check(cells.time_to_trigger_steps >= 1, "time_to_trigger_steps", "a time-to-trigger >= 1 step");
  cells.interruption_steps = reader.Integer("interruption_steps", cells.interruption_steps);
  reader.Check(cells.interruption_steps >= 0, "interruption_steps", "an interruption >= 0 steps");
  if (reader.Has("range_m")) {
    cells.range_m = reader.Number("range_m");
    reader.Check(*cells.range_m > 0.0, "range_m", "a range > 0 m");
  }
  reader.Finish();
  return cells;
}

BackhaulConfig ReadBackhaul(MapReader& reader) {
  BackhaulConfig backhaul;
  backhaul.capacity = reader.Integer("capacity", backhaul.capacity);
  reader.Check(backhaul.capacity >= 1, "capacity", "a capacity >= 1 packet");
  backhaul.latency_steps = reader.Integer("latency_steps", backhaul.latency_steps);
  reader.Check(backhaul.latency_steps >= 1, "latency_steps", "a latency >= 1 step");
  backhaul.all_pairs = reader.Choice("links", {"neighbours", "all_pairs"}, "neighbours") == "all_pairs";
  reader.Finish();
  return backhaul;
}

}  // namespace

void ReadCorridor(MapReader& reader, NetworkConfig& network) {
  if (auto cells = reader.Child("cells")) {
    reader.Check(!network.base_stations.empty(), "cells", "network.base_stations to serve the vehicles");
    reader.Check(!network.v2v_links, "cells",
                 "network.v2v_links: false (a corridor has radio links to its cells only)");
    network.cells = ReadCells(*cells);
  }
  if (auto backhaul = reader.Child("backhaul")) {
    reader.Check(network.cells.has_value(), "backhaul", "network.cells as well: a backhaul joins serving cells");
    network.backhaul = ReadBackhaul(*backhaul);
  }
}

}  // namespace tandem::scenario_detail

namespace tandem {

double CellRange(const NetworkConfig& network) {
  const PathLossConfig& curve = network.channel.path_loss;
  return network.cells && network.cells->range_m ? *network.cells->range_m : curve.midpoint_m + 5.0 * curve.width_m;
}

}  // namespace tandem
