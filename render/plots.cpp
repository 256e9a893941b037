#include "render/plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/errors.h"
#include "core/number_format.h"
#include "render/chart.h"
#include "render/plot_window.h"

namespace tandem::render {
namespace {

std::string Format(double value, int decimals) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace

Canvas PlotFigure3(const std::vector<RunData>& runs) {
  Canvas canvas = NewCanvas();
  const std::string scenario = runs.empty() ? "" : runs.front().scenario;
  // A long run is shown in a window, at full resolution, like its other plots.
  const bool windowed = !runs.empty() && IsLongRun(runs.front());
  const StepWindow window = windowed ? WindowOf(runs.front()) : StepWindow{};
  const double t = runs.empty() ? 0.0 : runs.front().step_length_s;
  const std::string span = windowed ? ", " + Format(window.begin * t, 0) + "-" + Format(window.end * t, 0) + " s" : "";
  DrawHeading(canvas, "Control input and distance to reference (" + scenario + span + ", cf. the paper's Fig. 3)");
  const auto areas = GridBelowLegend(canvas, 2, 2);
  auto shown = [&](Series series) { return windowed ? InWindow(series, window, t) : series; };
  std::vector<Panel> panels(4);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunData& run = runs[i];
    if (run.vehicles.empty()) continue;
    const cv::Scalar color = PaletteColor(i);
    for (std::size_t v = 0; v < 2 && v < run.vehicles.size(); ++v) {
      const VehicleTrace& trace = run.vehicles[v];
      panels[v].series.push_back(shown({run.method, color, trace.time_s, trace.accel_mps2}));
      panels[2 + v].series.push_back(shown({run.method, color, trace.time_s, trace.error_m}));
    }
  }
  const std::string leader = runs.empty() || runs.front().vehicles.empty() ? "leader" : runs.front().vehicles[0].id;
  const std::string follower =
      runs.empty() || runs.front().vehicles.size() < 2 ? "follower" : runs.front().vehicles[1].id;
  panels[0].title = "(a) input of the leader, " + leader;
  panels[1].title = "(b) input of the first follower, " + follower;
  panels[2].title = "(c) " + leader + ": position minus its reference trajectory";
  panels[3].title = "(d) " + follower + ": gap minus the desired gap";
  for (int p = 0; p < 4; ++p) {
    panels[static_cast<std::size_t>(p)].area = areas[static_cast<std::size_t>(p)];
    panels[static_cast<std::size_t>(p)].x_label = "time [s]";
    panels[static_cast<std::size_t>(p)].y_label = p < 2 ? "acceleration [m/s^2]" : "distance [m]";
    panels[static_cast<std::size_t>(p)].legend = false;
    DrawPanel(canvas, panels[static_cast<std::size_t>(p)]);
  }
  DrawFigureLegend(canvas, panels[0].series);
  return canvas;
}

namespace {

// The schedule shows at most this many steps, so that a hop stays a block.
constexpr int kScheduleSteps = 60;

// More than kScheduleSteps is a barcode at this width: a window of them,
// from the long run's window of interest or the first failed attempt.
StepWindow ScheduleWindow(const RunData& run) {
  if (run.steps <= kScheduleSteps) return {0, std::max(run.steps, 1), ""};
  StepWindow window = IsLongRun(run) ? WindowOf(run) : StepWindow{0, 0, "from the first failed attempt"};
  if (!IsLongRun(run)) {
    for (const HopRow& h : run.hops) {
      if (h.attempts > (h.success_step ? 1 : 0)) {
        window.begin = std::max(0, h.start_step - kScheduleSteps / 6);
        break;
      }
    }
  }
  window.begin = std::min(window.begin, std::max(0, run.steps - kScheduleSteps));
  window.end = window.begin + kScheduleSteps;
  return window;
}

// A colour per flow, in the order the hops first name them.
class FlowColours {
 public:
  explicit FlowColours(const RunData& run) : run_(run) {
    for (const HopRow& h : run.hops) {
      if (std::find(flows_.begin(), flows_.end(), FlowOf(h.packet_id)) == flows_.end()) {
        flows_.push_back(FlowOf(h.packet_id));
      }
    }
  }
  cv::Scalar Of(int packet_id) const {
    const auto at = std::find(flows_.begin(), flows_.end(), FlowOf(packet_id)) - flows_.begin();
    return PaletteColor(static_cast<std::size_t>(at));
  }
  std::vector<Series> Legend() const {
    std::vector<Series> legend;
    for (std::size_t f = 0; f < flows_.size(); ++f) {
      legend.push_back({"flow " + flows_[f], PaletteColor(f), {}, {}, false, false, 8});
    }
    return legend;
  }

 private:
  std::string FlowOf(int packet_id) const {
    const auto i = static_cast<std::size_t>(packet_id);
    return i < run_.packets.size() ? run_.packets[i].flow : std::string("?");
  }
  const RunData& run_;
  std::vector<std::string> flows_;
};

}  // namespace

std::optional<Canvas> PlotSchedule(const RunData& run) {
  if (run.hops.empty()) return std::nullopt;
  std::vector<std::string> groups;
  for (const HopRow& h : run.hops) {
    for (const auto& g : h.groups) {
      if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
    }
  }
  std::sort(groups.begin(), groups.end());
  Canvas canvas = NewCanvas();
  const bool windowed = run.steps > kScheduleSteps;
  const StepWindow window = ScheduleWindow(run);
  const std::string span =
      windowed ? ", steps " + std::to_string(window.begin) + "-" + std::to_string(window.end) + " " + window.why : "";
  DrawHeading(canvas, "Network schedule by conflict group (" + run.scenario + ", " + run.method + span + ")");
  // Colour by flow, with a legend: packets are too many to tell apart.
  const FlowColours colours(run);
  DrawFigureLegend(canvas, colours.Legend());
  const cv::Rect area(0, kFigureLegendTop + kFigureLegendHeight, canvas.width(),
                      canvas.height() - kFigureLegendTop - kFigureLegendHeight);
  const cv::Rect plot(area.x + 150, area.y + 40, area.width - 180, area.height - 120);
  const int first = window.begin;
  const int shown_steps = std::max(window.end - window.begin, 1);
  const double px_per_step = static_cast<double>(plot.width) / shown_steps;
  const double row = static_cast<double>(plot.height) / static_cast<double>(groups.size());
  canvas.Rectangle(plot, {0, 0, 0}, 1.0);
  const int tick = std::max(1, static_cast<int>(NiceStep(shown_steps, 12)));
  for (int s = (first + tick - 1) / tick * tick; s <= window.end; s += tick) {
    const int x = plot.x + static_cast<int>((s - first) * px_per_step);
    canvas.Line(cv::Point(x, plot.y), cv::Point(x, plot.y + plot.height), {225, 225, 225});
    const cv::Size size = TextSize(std::to_string(s), 0.5);
    PutText(canvas, std::to_string(s), {x - size.width / 2, plot.y + plot.height + 22}, 0.5, {110, 110, 110});
  }
  PutText(canvas, "step", {plot.x + plot.width / 2 - 20, plot.y + plot.height + 50}, 0.55, {0, 0, 0});
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const int y = plot.y + static_cast<int>(static_cast<double>(g) * row);
    PutText(canvas, groups[g], {area.x + 10, y + static_cast<int>(row / 2) + 5}, 0.5, {0, 0, 0});
    canvas.Line(cv::Point(plot.x, y), cv::Point(plot.x + plot.width, y), {235, 235, 235});
  }
  canvas.ClipTo(plot);
  for (const HopRow& h : run.hops) {
    if (h.start_step + h.reserved_steps < first || h.start_step > window.end) continue;
    const cv::Scalar color = colours.Of(h.packet_id);
    for (const auto& g : h.groups) {
      const auto gi = static_cast<double>(std::find(groups.begin(), groups.end(), g) - groups.begin());
      const double y0 = plot.y + gi * row + row * 0.15;
      const double y1 = plot.y + (gi + 1) * row - row * 0.15;
      const double x0 = plot.x + (h.start_step - first) * px_per_step;
      const double x_used = plot.x + (h.start_step - first + h.attempts) * px_per_step;
      const double x_reserved = plot.x + (h.start_step - first + h.reserved_steps) * px_per_step;
      // Reserved but freed after an early success: outlined only.
      canvas.Rectangle({x0, y0, std::max(x_reserved - 1 - x0, 1.0), y1 - y0}, color, 1.0);
      canvas.FillRectangle({x0, y0, std::max(x_used - 1 - x0, 1.0), y1 - y0}, color);
      // Each failed attempt: a black cross on its step.
      const int failed = h.success_step ? h.attempts - 1 : h.attempts;
      for (int a = 0; a < failed; ++a) {
        const double xa = plot.x + (h.start_step - first + a + 0.5) * px_per_step;
        const double ym = (y0 + y1) / 2;
        const double d = std::max(2.0, std::min(6.0, std::floor(px_per_step / 3)));
        canvas.Line({xa - d, ym - d}, {xa + d, ym + d}, {0, 0, 0});
        canvas.Line({xa - d, ym + d}, {xa + d, ym - d}, {0, 0, 0});
      }
    }
  }
  canvas.EndClip();
  PutText(canvas, "filled: attempts made, outline: reservation, x: failed attempt; colour: the packet's flow",
          {plot.x, area.y + 28}, 0.55, {60, 60, 60});
  return canvas;
}

Canvas PlotTable(const ResultsTable& table) {
  Canvas canvas = NewCanvas();
  DrawHeading(canvas, "Performance measure per vehicle (" + table.scenario + ")");
  const std::vector<std::string>& header = table.header;
  std::vector<std::vector<std::string>> rows;
  for (const ResultsTable::Row& r : table.rows) {
    std::vector<std::string> row = {(r.paper ? "paper " : "Tandem ") + r.method};
    for (std::size_t c = 0; c < r.values.size(); ++c) {
      const bool count = header[c + 1] == "collisions";
      if (r.paper && count) break;  // the paper's table has no collision column
      row.push_back(count ? FormatFixed(r.values[c], 0) : FormatSignificant(r.values[c], 4));
    }
    rows.push_back(row);
  }
  // Columns share the canvas; the text shrinks when there are many vehicles.
  const int columns = static_cast<int>(header.size());
  const int first_width = 300;
  const int column_width = std::min(180, (kCanvasWidth - 100 - first_width) / std::max(1, columns - 1));
  // The widest cell fits its column with a margin: large numbers never run
  // into their neighbours.
  int widest = 1;
  for (const auto& row : rows) {
    for (std::size_t c = 1; c < row.size(); ++c) widest = std::max(widest, TextSize(row[c], 0.8, 2).width);
  }
  for (std::size_t c = 1; c < header.size(); ++c) widest = std::max(widest, TextSize(header[c], 0.8, 2).width);
  const double scale = std::min({0.8, 0.8 * column_width / 150.0, 0.8 * (column_width - 20) / widest});
  const int width = first_width + column_width * (columns - 1);
  const int left = (canvas.width() - width) / 2;
  const int row_height = 56;
  const int top = 130;
  auto cell_x = [&](int c) { return c == 0 ? left + 20 : left + first_width + column_width * c - 10; };
  for (int c = 0; c < columns; ++c) {
    const std::string& text = header[static_cast<std::size_t>(c)];
    PutText(canvas, text, {c == 0 ? cell_x(0) : cell_x(c) - TextSize(text, scale, 2).width, top}, scale, {0, 0, 0}, 2);
  }
  canvas.Line(cv::Point(left, top + 18), cv::Point(left + width, top + 18), {0, 0, 0}, 2.0);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int y = top + 18 + row_height * static_cast<int>(r + 1) - 18;
    if (r % 2 == 1) canvas.FillRectangle(cv::Rect(left, y - 36, width, 54), {245, 245, 245});
    const bool is_paper = rows[r][0].rfind("paper", 0) == 0;
    const cv::Scalar color = is_paper ? cv::Scalar(110, 110, 110) : cv::Scalar(0, 0, 0);
    for (int c = 0; c < columns && c < static_cast<int>(rows[r].size()); ++c) {
      const std::string& text = rows[r][static_cast<std::size_t>(c)];
      const int thickness = is_paper ? 1 : 2;
      PutText(canvas, text, {c == 0 ? cell_x(0) : cell_x(c) - TextSize(text, scale, thickness).width, y}, scale, color,
              thickness);
    }
  }
  const int bottom = top + 18 + row_height * static_cast<int>(rows.size()) + 10;
  canvas.Line(cv::Point(left, bottom), cv::Point(left + width, bottom), {0, 0, 0}, 2.0);
  const std::string caption =
      "Sum over the run of the weighted quadratic deviations of J1 (docs/method.md 2.7); state only: without the input "
      "term";
  const bool has_paper = std::any_of(table.rows.begin(), table.rows.end(), [](const auto& r) { return r.paper; });
  PutText(canvas, caption + (has_paper ? "; grey: the paper's Table 1." : "."), {left, bottom + 40}, 0.6, {60, 60, 60});
  return canvas;
}

}  // namespace tandem::render
