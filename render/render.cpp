#include "render/render.h"

#include "render/plots.h"
#include "render/run_data.h"
#include "render/video.h"

namespace tandem::render {
namespace {

// Every plot of one run, and its video.
void RenderRun(const RunData& run, const std::filesystem::path& plots, const std::filesystem::path& videos,
               const std::string& prefix, RenderResult& result) {
  const auto speed_gap = plots / (prefix + "speed_gap.png");
  PlotSpeedAndGap(run, speed_gap);
  result.plots.push_back(speed_gap);
  const auto delays = plots / (prefix + "delays.png");
  if (PlotDelays(run, delays)) result.plots.push_back(delays);
  const auto schedule = plots / (prefix + "schedule.png");
  if (PlotSchedule(run, schedule)) result.plots.push_back(schedule);
  const auto video = videos / (run.scenario + "_" + run.method + ".mp4");
  RenderVideo(run, video);
  result.videos.push_back(video);
}

}  // namespace

RenderResult RenderFolder(const std::filesystem::path& dir) {
  RenderResult result;
  const auto plots = dir / "plots";
  const auto videos = dir / "video";
  if (std::filesystem::exists(dir / "comparison.json")) {
    const ComparisonData comparison = ReadComparison(dir);
    PlotFigure3(comparison.runs, plots / "fig3.png");
    result.plots.push_back(plots / "fig3.png");
    PlotTable(comparison.runs, comparison.paper, comparison.scenario, plots / "results_table.png");
    result.plots.push_back(plots / "results_table.png");
    // The paper's method in detail: the first run with packets, else the first.
    const RunData* detail = comparison.runs.empty() ? nullptr : &comparison.runs.front();
    for (const RunData& run : comparison.runs) {
      if (!run.packets.empty()) {
        detail = &run;
        break;
      }
    }
    if (detail) RenderRun(*detail, plots, videos, detail->method + "_", result);
    return result;
  }
  const RunData run = ReadRun(dir);
  PlotFigure3({run}, plots / "fig3.png");
  result.plots.push_back(plots / "fig3.png");
  PlotTable({run}, {}, run.scenario, plots / "results_table.png");
  result.plots.push_back(plots / "results_table.png");
  RenderRun(run, plots, videos, "", result);
  return result;
}

}  // namespace tandem::render
