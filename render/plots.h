#pragma once

#include <optional>
#include <vector>

#include "render/canvas.h"
#include "render/results_table.h"
#include "render/run_data.h"

// The figures of docs/outputs.md, each a canvas of 1600 x 900 pixels that
// render.cpp saves as PNG, SVG and PDF (figure_file.h).
namespace tandem::render {

// The paper's Fig. 3: the inputs of the leader and the first follower, and
// each one's distance to its reference, one line per method.
Canvas PlotFigure3(const std::vector<RunData>& runs);
// Speed and gap of every vehicle over time.
Canvas PlotSpeedAndGap(const RunData& run);
// Per flow, predicted and realised delay by sending step, and each
// follower's information age over time. Nothing for a run without packets.
std::optional<Canvas> PlotDelays(const RunData& run);
// The schedule as a Gantt chart: a row per conflict group, hops coloured by
// packet, failed attempts marked. Nothing for a run without hops.
std::optional<Canvas> PlotSchedule(const RunData& run);
// String behaviour: each follower's peak |spacing error| by its position in
// the platoon, and that peak over the one ahead, one line per run (and per
// platoon). Nothing when no platoon has three followers.
std::optional<Canvas> PlotString(const std::vector<RunData>& runs);
// A corridor's cells (cell_plots.cpp): the vehicles each cell serves and
// the radio hops it carries over time; the handovers on a distance-time
// diagram. Nothing for a run without serving cells.
std::optional<Canvas> PlotCellLoad(const RunData& run);
std::optional<Canvas> PlotHandovers(const RunData& run);
// The results table (render/results_table.h), with the paper's rows where
// the comparison has them.
Canvas PlotTable(const ResultsTable& table);

}  // namespace tandem::render
