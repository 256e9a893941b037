// Plots of the vehicles' traces over time: speed and gap, and the delays
// and information ages of their messages.
#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "render/chart.h"
#include "render/plot_window.h"
#include "render/plots.h"

namespace tandem::render {
namespace {

const cv::Scalar kDesiredGapColor(150, 150, 150);
const cv::Scalar kCollisionColor(40, 40, 220);

std::string Seconds(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0f", s);
  return buffer;
}

// The desired gap: one grey line where every follower tracks the same gap
// (the DMPC's constant gap), else each follower's own, thin, in its colour
// (a headway policy's gap grows with speed).
std::vector<Series> DesiredGaps(const RunData& run) {
  std::vector<const VehicleTrace*> followers;
  for (const VehicleTrace& t : run.vehicles) {
    if (!t.leader && !t.desired_gap_m.empty()) followers.push_back(&t);
  }
  if (followers.empty()) return {};
  bool shared = true;
  for (const VehicleTrace* t : followers) {
    for (std::size_t k = 0; k < t->desired_gap_m.size() && shared; ++k) {
      const double a = t->desired_gap_m[k];
      const double b = followers.front()->desired_gap_m[std::min(k, followers.front()->desired_gap_m.size() - 1)];
      shared = (std::isnan(a) && std::isnan(b)) || std::abs(a - b) < 1e-9;
    }
  }
  if (shared)
    return {{"desired gap", kDesiredGapColor, followers.front()->time_s, followers.front()->desired_gap_m, false, false,
             2}};
  std::vector<Series> gaps;
  for (std::size_t v = 0; v < run.vehicles.size(); ++v) {
    const VehicleTrace& t = run.vehicles[v];
    if (t.leader || t.desired_gap_m.empty()) continue;
    gaps.push_back(
        {gaps.empty() ? "desired gaps (thin)" : "", PaletteColor(v), t.time_s, t.desired_gap_m, false, false, 1});
  }
  return gaps;
}

// Each collision, at the collider's gap when it began.
Series Collisions(const RunData& run) {
  Series marks{"collision", kCollisionColor, {}, {}, true, false, 2, true};
  for (const RunData::Collision& c : run.collisions) {
    for (const VehicleTrace& t : run.vehicles) {
      if (t.id != c.collider) continue;
      const auto k = static_cast<std::size_t>(std::max(0, c.step));
      marks.x.push_back(c.step * run.step_length_s);
      marks.y.push_back(k < t.gap_m.size() && std::isfinite(t.gap_m[k]) ? t.gap_m[k] : 0.0);
    }
  }
  return marks;
}

struct SpeedGapSeries {
  std::vector<Series> speed, gap;
};

SpeedGapSeries SeriesOf(const RunData& run) {
  SpeedGapSeries s;
  for (std::size_t v = 0; v < run.vehicles.size(); ++v) {
    const VehicleTrace& t = run.vehicles[v];
    s.speed.push_back({t.id, PaletteColor(v), t.time_s, t.speed_mps});
    if (!t.leader) s.gap.push_back({t.id, PaletteColor(v), t.time_s, t.gap_m});
  }
  for (Series& d : DesiredGaps(run)) s.gap.push_back(std::move(d));
  if (!run.collisions.empty()) s.gap.push_back(Collisions(run));
  return s;
}

}  // namespace

Canvas PlotSpeedAndGap(const RunData& run) {
  Canvas canvas = NewCanvas();
  const std::string collisions =
      run.collisions.empty() ? "" : ", " + std::to_string(run.collisions.size()) + " collisions";
  DrawHeading(canvas, "Speed and gap of every vehicle (" + run.scenario + ", " + run.method + collisions + ")");
  const SpeedGapSeries all = SeriesOf(run);
  const bool windowed = IsLongRun(run);
  const auto areas = GridBelowLegend(canvas, windowed ? 2 : 1, 2);
  Panel speed{areas[0], "speed", "time [s]", "speed [m/s]", {}, std::nullopt};
  Panel gap{areas[1], "bumper-to-bumper gap to the predecessor", "time [s]", "gap [m]", {}, std::nullopt};
  speed.legend = gap.legend = false;
  std::vector<Series> legend = all.speed;
  legend.insert(legend.end(), all.gap.begin(), all.gap.end());
  DrawFigureLegend(canvas, legend);
  if (!windowed) {
    speed.series = all.speed;
    gap.series = all.gap;
    DrawPanel(canvas, speed);
    DrawPanel(canvas, gap);
    return canvas;
  }
  // The whole run as each bucket's mean with its range shaded; below, a
  // window at full resolution.
  speed.title = "speed, whole run (range shaded, line: mean over 8 buckets)";
  gap.title = "gap, whole run (range shaded, line: mean over 8 buckets)";
  for (const Series& s : all.speed) speed.series.push_back(Decimated(s, kDecimatedPoints));
  for (const Series& s : all.gap) gap.series.push_back(s.markers ? s : Decimated(s, kDecimatedPoints));
  DrawPanel(canvas, speed);
  DrawPanel(canvas, gap);
  const StepWindow window = WindowOf(run);
  const std::string span =
      Seconds(window.begin * run.step_length_s) + "-" + Seconds(window.end * run.step_length_s) + " s, " + window.why;
  Panel speed_zoom{areas[2], "speed, " + span, "time [s]", "speed [m/s]", {}, std::nullopt};
  Panel gap_zoom{areas[3], "gap, " + span, "time [s]", "gap [m]", {}, std::nullopt};
  speed_zoom.legend = gap_zoom.legend = false;
  for (const Series& s : all.speed) speed_zoom.series.push_back(InWindow(s, window, run.step_length_s));
  for (const Series& s : all.gap) gap_zoom.series.push_back(InWindow(s, window, run.step_length_s));
  DrawPanel(canvas, speed_zoom);
  DrawPanel(canvas, gap_zoom);
  return canvas;
}

std::optional<Canvas> PlotDelays(const RunData& run) {
  if (run.packets.empty()) return std::nullopt;
  std::vector<std::string> flows;
  for (const PacketRow& p : run.packets) {
    if (std::find(flows.begin(), flows.end(), p.flow) == flows.end()) flows.push_back(p.flow);
  }
  const std::size_t shown = std::min<std::size_t>(flows.size(), 3);
  Canvas canvas = NewCanvas();
  DrawHeading(canvas, "Predicted and realised delays, and information age (" + run.scenario + ", " + run.method + ")");
  const auto areas = GridBelowLegend(canvas, 2, static_cast<int>(std::max<std::size_t>(shown, 1)));
  std::vector<Series> legend;
  for (std::size_t f = 0; f < shown; ++f) {
    Panel panel{areas[f],    "flow " + flows[f] + ": delay by sending step", "sending step", "delay [steps]", {},
                std::nullopt};
    // Greys, so that the followers' palette colours below mean vehicles only.
    Series predicted{"predicted delay", cv::Scalar(90, 90, 90), {}, {}, true, true};
    Series realised{"realised delay", cv::Scalar(0, 0, 0), {}, {}, true};
    for (const PacketRow& p : run.packets) {
      if (p.flow != flows[f]) continue;
      if (p.predicted_arrival_step) {
        predicted.x.push_back(p.sent_step);
        predicted.y.push_back(*p.predicted_arrival_step - p.sent_step);
      }
      if (p.arrival_step) {
        realised.x.push_back(p.sent_step);
        realised.y.push_back(*p.arrival_step - p.sent_step);
      }
    }
    panel.series = {predicted, realised};
    panel.legend = false;
    if (legend.empty()) legend = panel.series;
    DrawPanel(canvas, panel);
  }
  // Information age of every follower, across the bottom row: a step
  // function (an age holds for its whole step), windowed on long runs.
  const cv::Rect bottom(areas[shown].x, areas[shown].y, canvas.width(), areas[shown].height);
  const bool windowed = IsLongRun(run);
  const StepWindow window = windowed ? WindowOf(run) : StepWindow{0, run.steps, ""};
  const std::string span = windowed ? ", " + Seconds(window.begin * run.step_length_s) + "-" +
                                          Seconds(window.end * run.step_length_s) + " s, " + window.why
                                    : "";
  Panel age{bottom, "information age used by each follower" + span, "time [s]", "age [steps]", {}, std::nullopt};
  for (std::size_t v = 0; v < run.vehicles.size(); ++v) {
    const VehicleTrace& t = run.vehicles[v];
    if (t.leader) continue;
    Series series{t.id, PaletteColor(v), t.time_s, t.info_age};
    series.steps = true;
    age.series.push_back(windowed ? InWindow(series, window, run.step_length_s) : series);
  }
  age.legend = false;
  legend.insert(legend.end(), age.series.begin(), age.series.end());
  DrawFigureLegend(canvas, legend);
  DrawPanel(canvas, age);
  return canvas;
}

}  // namespace tandem::render
