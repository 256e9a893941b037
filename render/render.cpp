#include "render/render.h"

#include <optional>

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

// Where the figures go, and in which formats.
class Figures {
 public:
  Figures(const std::filesystem::path& dir, const FigureFormats& formats, RenderResult& result)
      : dir_(dir), formats_(formats), result_(result) {}
  void Save(const std::optional<Canvas>& figure, const std::string& name) const {
    if (!figure) return;
    const auto written = SaveFigure(*figure, dir_ / name, formats_);
    result_.plots.insert(result_.plots.end(), written.begin(), written.end());
    ++result_.figures;
  }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  const FigureFormats& formats_;
  RenderResult& result_;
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
void NetworkPlots(const RunData& run, const Figures& figures, const std::string& prefix, const Steps& steps) {
  steps.Say("delays and schedule of " + run.method);
  figures.Save(PlotDelays(run), prefix + "delays");
  figures.Save(PlotSchedule(run), prefix + "schedule");
  figures.Save(PlotCellLoad(run), prefix + "cells");
  figures.Save(PlotHandovers(run), prefix + "handovers");
}

void SpeedAndGap(const RunData& run, const Figures& figures, const std::string& prefix, const Steps& steps) {
  steps.Say("speed and gap of " + run.method);
  figures.Save(PlotSpeedAndGap(run), prefix + "speed_gap");
}

// The results table as a figure, and as CSV, Markdown and LaTeX beside it.
void Table(const ResultsTable& table, const Figures& figures, RenderResult& result) {
  figures.Save(PlotTable(table), "results_table");
  result.tables = WriteResultsTableFiles(table, figures.dir() / "results_table.png");
}

}  // namespace

RenderResult RenderFolder(const std::filesystem::path& dir, const RenderProgress& progress,
                          const FigureFormats& formats) {
  RenderResult result;
  const Steps steps(progress);
  const Figures figures(dir / "plots", formats, result);
  const auto videos = dir / "video";
  if (std::filesystem::exists(dir / "comparison.json")) {
    steps.Say("reading " + dir.string());
    const ComparisonData comparison = ReadComparison(dir);
    steps.Say("fig3 and the results table");
    figures.Save(PlotFigure3(comparison.runs), "fig3");
    Table(BuildResultsTable(comparison.runs, comparison.paper, comparison.scenario), figures, result);
    figures.Save(PlotString(comparison.runs), "string");
    // Speed and gap of every method, so that each one's collisions show.
    for (const RunData& run : comparison.runs) SpeedAndGap(run, figures, run.method + "_", steps);
    // The paper's method in detail: the first run with packets, else the first.
    const RunData* detail = comparison.runs.empty() ? nullptr : &comparison.runs.front();
    for (const RunData& run : comparison.runs) {
      if (!run.packets.empty()) {
        detail = &run;
        break;
      }
    }
    if (detail) {
      NetworkPlots(*detail, figures, detail->method + "_", steps);
      Video(*detail, videos, steps, result);
    }
    return result;
  }
  steps.Say("reading " + dir.string());
  const RunData run = ReadRun(dir);
  steps.Say("fig3 and the results table");
  figures.Save(PlotFigure3({run}), "fig3");
  Table(BuildResultsTable({run}, {}, run.scenario), figures, result);
  SpeedAndGap(run, figures, "", steps);
  figures.Save(PlotString({run}), "string");
  NetworkPlots(run, figures, "", steps);
  Video(run, videos, steps, result);
  return result;
}

}  // namespace tandem::render
