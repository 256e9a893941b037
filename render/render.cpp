#include "render/render.h"

#include "render/plots.h"
#include "render/results_table.h"
#include "render/run_data.h"
#include "render/video.h"

namespace tandem::render {
namespace {

class Steps {
 public:
  explicit Steps(const RenderProgress& progress) : progress_(progress) {}
  void Say(const std::string& what) const {
    if (progress_) progress_(what, 0, 1);
  }
  std::function<void(std::size_t, std::size_t)> Frames(const std::string& what) const {
    if (!progress_) return {};
    return [this, what](std::size_t done, std::size_t total) { progress_(what, done, total); };
  }

 private:
  const RenderProgress& progress_;
};

void Video(const RunData& run, const std::filesystem::path& videos, const Steps& steps, RenderResult& result) {
  const auto video = videos / (run.scenario + "_" + run.method + ".mp4");
  const std::string codec = RenderVideo(run, video, steps.Frames("video " + video.filename().string()));
  if (codec != "h264") {
    result.warnings.push_back(video.string() + " is MPEG-4 Part 2 (" + codec +
                              "): OpenCV's FFmpeg has no H.264 encoder here, so browsers may not play it");
  }
  result.videos.push_back(video);
}

// The figures of one run's network: delays and ages, and the schedule.
void NetworkPlots(const RunData& run, const std::filesystem::path& plots, const std::string& prefix, const Steps& steps,
                  RenderResult& result) {
  steps.Say("delays and schedule of " + run.method);
  const auto delays = plots / (prefix + "delays.png");
  if (PlotDelays(run, delays)) result.plots.push_back(delays);
  const auto schedule = plots / (prefix + "schedule.png");
  if (PlotSchedule(run, schedule)) result.plots.push_back(schedule);
}

void SpeedAndGap(const RunData& run, const std::filesystem::path& plots, const std::string& prefix, const Steps& steps,
                 RenderResult& result) {
  steps.Say("speed and gap of " + run.method);
  const auto speed_gap = plots / (prefix + "speed_gap.png");
  PlotSpeedAndGap(run, speed_gap);
  result.plots.push_back(speed_gap);
}

// The results table as an image, and as CSV, Markdown and LaTeX beside it.
void Table(const ResultsTable& table, const std::filesystem::path& plots, RenderResult& result) {
  PlotTable(table, plots / "results_table.png");
  result.plots.push_back(plots / "results_table.png");
  result.tables = WriteResultsTableFiles(table, plots / "results_table.png");
}

}  // namespace

RenderResult RenderFolder(const std::filesystem::path& dir, const RenderProgress& progress) {
  RenderResult result;
  const Steps steps(progress);
  const auto plots = dir / "plots";
  const auto videos = dir / "video";
  if (std::filesystem::exists(dir / "comparison.json")) {
    steps.Say("reading " + dir.string());
    const ComparisonData comparison = ReadComparison(dir);
    steps.Say("fig3 and the results table");
    PlotFigure3(comparison.runs, plots / "fig3.png");
    result.plots.push_back(plots / "fig3.png");
    Table(BuildResultsTable(comparison.runs, comparison.paper, comparison.scenario), plots, result);
    if (PlotString(comparison.runs, plots / "string.png")) result.plots.push_back(plots / "string.png");
    // Speed and gap of every method, so that each one's collisions show.
    for (const RunData& run : comparison.runs) SpeedAndGap(run, plots, run.method + "_", steps, result);
    // The paper's method in detail: the first run with packets, else the first.
    const RunData* detail = comparison.runs.empty() ? nullptr : &comparison.runs.front();
    for (const RunData& run : comparison.runs) {
      if (!run.packets.empty()) {
        detail = &run;
        break;
      }
    }
    if (detail) {
      NetworkPlots(*detail, plots, detail->method + "_", steps, result);
      Video(*detail, videos, steps, result);
    }
    return result;
  }
  steps.Say("reading " + dir.string());
  const RunData run = ReadRun(dir);
  steps.Say("fig3 and the results table");
  PlotFigure3({run}, plots / "fig3.png");
  result.plots.push_back(plots / "fig3.png");
  Table(BuildResultsTable({run}, {}, run.scenario), plots, result);
  SpeedAndGap(run, plots, "", steps, result);
  if (PlotString({run}, plots / "string.png")) result.plots.push_back(plots / "string.png");
  NetworkPlots(run, plots, "", steps, result);
  Video(run, videos, steps, result);
  return result;
}

}  // namespace tandem::render
