#pragma once

#include <filesystem>
#include <vector>

#include "render/results_table.h"
#include "render/run_data.h"

// The plots of docs/outputs.md, each a PNG of 1600 x 900 pixels.
namespace tandem::render {

// The paper's Fig. 3: the inputs of the leader and the first follower, and
// each one's distance to its reference, one line per method.
void PlotFigure3(const std::vector<RunData>& runs, const std::filesystem::path& file);
// Speed and gap of every vehicle over time.
void PlotSpeedAndGap(const RunData& run, const std::filesystem::path& file);
// Per flow, predicted and realised delay by sending step, and each
// follower's information age over time. Nothing for a run without packets.
bool PlotDelays(const RunData& run, const std::filesystem::path& file);
// The schedule as a Gantt chart: a row per conflict group, hops coloured by
// packet, failed attempts marked. Nothing for a run without hops.
bool PlotSchedule(const RunData& run, const std::filesystem::path& file);
// String behaviour: each follower's peak |spacing error| by its position in
// the platoon, and that peak over the one ahead, one line per run (and per
// platoon). Nothing when no platoon has three followers.
bool PlotString(const std::vector<RunData>& runs, const std::filesystem::path& file);
// The results table (render/results_table.h), with the paper's rows where
// the comparison has them.
void PlotTable(const ResultsTable& table, const std::filesystem::path& file);

}  // namespace tandem::render
