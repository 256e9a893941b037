#include "render/campaign_plots.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "core/errors.h"
#include "core/stats.h"
#include "render/chart.h"
#include "render/figure_file.h"
#include "render/table_file.h"

namespace tandem::render {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMaxPanels = 4;

// The grid paths: report.csv's columns between `variant` and `method`.
std::vector<std::string> GridPaths(const TableFile& report) {
  std::vector<std::string> paths;
  for (std::size_t c = report.Column("variant") + 1; c < report.Column("method"); ++c) {
    paths.push_back(report.Header(c));
  }
  return paths;
}

std::vector<std::string> Methods(const TableFile& table) {
  std::vector<std::string> methods;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const std::string& method = table.Text(r, table.Column("method"));
    if (std::find(methods.begin(), methods.end(), method) == methods.end()) methods.push_back(method);
  }
  return methods;
}

// A swept value on the x axis: log10 where the values span two decades.
struct XAxis {
  bool log{false};
  bool numeric{true};
  std::vector<std::string> values;  // distinct, in first-seen order
  double At(const std::string& text) const {
    const auto at = std::find(values.begin(), values.end(), text);
    if (!numeric) return static_cast<double>(at - values.begin());
    const double value = std::stod(text);
    return log ? std::log10(value) : value;
  }
};

XAxis AxisOf(const TableFile& report, std::size_t column) {
  XAxis axis;
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (std::size_t r = 0; r < report.rows(); ++r) {
    const std::string& text = report.Text(r, column);
    if (std::find(axis.values.begin(), axis.values.end(), text) == axis.values.end()) axis.values.push_back(text);
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0') {
      axis.numeric = false;
      continue;
    }
    low = std::min(low, value);
    high = std::max(high, value);
  }
  axis.log = axis.numeric && low > 0 && high / low >= 100.0;
  return axis;
}

// Two grid paths of one zip group: each one's value fixes the other's.
bool Coupled(const TableFile& report, const std::string& a, const std::string& b) {
  std::set<std::string> as, bs, pairs;
  for (std::size_t r = 0; r < report.rows(); ++r) {
    const std::string& x = report.Text(r, report.Column(a));
    const std::string& y = report.Text(r, report.Column(b));
    as.insert(x);
    bs.insert(y);
    pairs.insert(x + "\n" + y);
  }
  return as.size() > 1 && pairs.size() == as.size() && pairs.size() == bs.size();
}

std::string Shortened(const std::string& text, std::size_t max_chars) {
  return text.size() <= max_chars ? text : text.substr(0, max_chars - 3) + "...";
}

// The values of the grid paths that do not move with `swept`: which panel a
// row belongs in.
std::string OtherValues(const TableFile& report, std::size_t row, const std::vector<std::string>& paths,
                        const std::string& swept) {
  std::string key;
  for (const std::string& path : paths) {
    if (path == swept || Coupled(report, path, swept)) continue;
    if (!key.empty()) key += ", ";
    key += path + "=" + report.Text(row, report.Column(path));
  }
  return key;
}

// What a figure's panels show: the ratio to worst-case where the campaign
// ran worst-case, else the totals themselves (log10 where they span two
// decades: a string-unstable run costs a million times a stable one).
struct Measure {
  std::string column;  // report.csv's prefix of _median, _ci_low, _ci_high
  std::string label;
  bool ratio{true};
  bool log{false};
};

std::vector<Measure> MeasuresOf(const TableFile& report, const std::vector<std::string>& methods) {
  if (std::find(methods.begin(), methods.end(), "worst-case") != methods.end()) {
    return {{"ratio_to_worst_case", "total / worst-case", true, false},
            {"state_ratio_to_worst_case", "state-only total / worst-case", true, false}};
  }
  std::vector<Measure> measures = {{"total", "total", false, false}, {"state_total", "state-only total", false, false}};
  for (Measure& measure : measures) {
    double low = std::numeric_limits<double>::infinity();
    double high = 0.0;
    for (std::size_t r = 0; r < report.rows(); ++r) {
      const auto value = report.OptionalNumber(r, report.Column(measure.column + "_median"));
      if (!value) continue;
      low = std::min(low, *value);
      high = std::max(high, *value);
    }
    measure.log = low > 0.0 && high / low >= 100.0;
    if (measure.log) measure.label = "log10 " + measure.label;
  }
  return measures;
}

Panel RatioPanel(const TableFile& report, const std::vector<std::size_t>& rows, const std::vector<std::string>& methods,
                 const XAxis& axis, const std::string& swept, const Measure& measure) {
  Panel panel;
  panel.x_label = axis.log ? "log10 " + swept : (axis.numeric ? swept : swept + " (value number)");
  panel.y_label = measure.label;
  auto shown = [&measure](std::optional<double> value) {
    if (!value) return kNan;
    return measure.log ? std::log10(*value) : *value;
  };
  for (std::size_t m = 0; m < methods.size(); ++m) {
    if (measure.ratio && methods[m] == "worst-case") continue;
    Series median{methods[m], PaletteColor(m), {}, {}, false, false, 2};
    Series low{"", PaletteColor(m), {}, {}, false, false, 1};
    Series high{"", PaletteColor(m), {}, {}, false, false, 1};
    Series dots{"", PaletteColor(m), {}, {}, true, false, 2};
    Series bars{"", PaletteColor(m), {}, {}, false, false, 1};
    for (std::size_t r : rows) {
      if (report.Text(r, report.Column("method")) != methods[m]) continue;
      const double x = axis.At(report.Text(r, report.Column(swept)));
      const double mid = shown(report.OptionalNumber(r, report.Column(measure.column + "_median")));
      const double lo = shown(report.OptionalNumber(r, report.Column(measure.column + "_ci_low")));
      const double hi = shown(report.OptionalNumber(r, report.Column(measure.column + "_ci_high")));
      median.x.push_back(x);
      median.y.push_back(mid);
      low.x.push_back(x);
      low.y.push_back(lo);
      high.x.push_back(x);
      high.y.push_back(hi);
      dots.x.push_back(x);
      dots.y.push_back(mid);
      bars.x.insert(bars.x.end(), {x, x, kNan});
      bars.y.insert(bars.y.end(), {lo, hi, kNan});
    }
    if (median.x.empty()) continue;
    for (Series* s : {&median, &low, &high, &dots, &bars}) panel.series.push_back(*s);
  }
  // The line where a method does as well as worst-case.
  if (measure.ratio && !axis.values.empty()) {
    double x_low = std::numeric_limits<double>::infinity();
    double x_high = -x_low;
    for (const std::string& value : axis.values) {
      x_low = std::min(x_low, axis.At(value));
      x_high = std::max(x_high, axis.At(value));
    }
    panel.series.push_back({"", cv::Scalar(120, 120, 120), {x_low, x_high}, {1.0, 1.0}, false, false, 1});
  }
  return panel;
}

Canvas RatioFigure(const TableFile& report, const std::vector<std::string>& paths, const std::string& swept) {
  const XAxis axis = AxisOf(report, report.Column(swept));
  const std::vector<std::string> methods = Methods(report);
  std::vector<std::string> groups;
  std::map<std::string, std::vector<std::size_t>> rows_of;
  for (std::size_t r = 0; r < report.rows(); ++r) {
    const std::string key = OtherValues(report, r, paths, swept);
    if (!rows_of.count(key)) groups.push_back(key);
    rows_of[key].push_back(r);
  }
  if (groups.size() > kMaxPanels) groups.resize(kMaxPanels);
  const std::vector<Measure> measures = MeasuresOf(report, methods);
  Canvas canvas = NewCanvas();
  DrawHeading(canvas, Shortened((measures.front().ratio ? "Cost / worst-case against " : "Cost against ") + swept, 70) +
                          " (median, 95 % interval)");
  // One legend for the figure: every panel has the same methods in the
  // same colours.
  const auto areas = GridBelowLegend(canvas, 2, static_cast<int>(groups.size()));
  std::vector<Series> legend;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (int measure = 0; measure < 2; ++measure) {
      Panel panel =
          RatioPanel(report, rows_of[groups[g]], methods, axis, swept, measures[static_cast<std::size_t>(measure)]);
      panel.area = areas[static_cast<std::size_t>(measure) * groups.size() + g];
      const std::size_t room = 150 / groups.size();
      panel.title = Shortened((measure == 0 ? "full measure" : "state-only measure") +
                                  (groups[g].empty() ? std::string() : " | " + groups[g]),
                              room);
      panel.legend = false;
      legend.insert(legend.end(), panel.series.begin(), panel.series.end());
      DrawPanel(canvas, panel);
    }
  }
  DrawFigureLegend(canvas, legend);
  return canvas;
}

// Box (quartiles), whiskers (the farthest runs within 1.5 IQR) and the
// median, at x = position; outliers as rings.
void AddBox(Panel& panel, const std::string& label, const cv::Scalar& color, double position,
            std::vector<double> values) {
  if (values.empty()) return;
  const double q1 = Quantile(values, 0.25), q2 = Median(values), q3 = Quantile(values, 0.75);
  const double reach = 1.5 * (q3 - q1);
  double lo = q2, hi = q2;
  Series outliers{"", color, {}, {}, true, true, 2};
  for (double v : values) {
    if (v < q1 - reach || v > q3 + reach) {
      outliers.x.push_back(position);
      outliers.y.push_back(v);
      continue;
    }
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  const double w = 0.3;
  Series box{label, color, {}, {}, false, false, 2};
  box.x = {position - w,     position + w,    position + w, position - w,     position - w,     kNan,
           position - w,     position + w,    kNan,         position,         position,         kNan,
           position,         position,        kNan,         position - w / 2, position + w / 2, kNan,
           position - w / 2, position + w / 2};
  box.y = {q1, q1, q3, q3, q1, kNan, q2, q2, kNan, q3, hi, kNan, q1, lo, kNan, hi, hi, kNan, lo, lo};
  panel.series.push_back(box);
  if (!outliers.x.empty()) panel.series.push_back(outliers);
}

// "v03: path=value, ...", from runs.csv's grid columns (between method and status).
std::string VariantLabel(const TableFile& runs, const std::string& variant) {
  std::string label = variant;
  for (std::size_t r = 0; r < runs.rows(); ++r) {
    if (runs.Text(r, runs.Column("variant")) != variant) continue;
    for (std::size_t c = runs.Column("method") + 1; c < runs.Column("status"); ++c) {
      label += c == runs.Column("method") + 1 ? ": " : ", ";
      label += runs.Header(c);
      label += '=';
      label += runs.Text(r, c);
    }
    break;
  }
  return label;
}

Canvas BoxFigure(const TableFile& runs) {
  const std::vector<std::string> methods = Methods(runs);
  std::vector<std::string> variants;
  for (std::size_t r = 0; r < runs.rows(); ++r) {
    const std::string& variant = runs.Text(r, runs.Column("variant"));
    if (std::find(variants.begin(), variants.end(), variant) == variants.end()) variants.push_back(variant);
  }
  const std::size_t shown = std::min<std::size_t>(variants.size(), 6);
  Canvas canvas = NewCanvas();
  DrawHeading(canvas, "Total cost over seeds (box: quartiles, whiskers: 1.5 IQR, rings: outliers)" +
                          std::string(variants.size() > shown ? ", first 6 variants" : ""));
  const int columns = shown <= 1 ? 1 : (shown <= 4 ? 2 : 3);
  const int rows =
      static_cast<int>((shown + static_cast<std::size_t>(columns) - 1) / static_cast<std::size_t>(columns));
  const auto areas = Grid(canvas, std::max(rows, 1), columns);
  for (std::size_t v = 0; v < shown; ++v) {
    Panel panel;
    panel.area = areas[v];
    panel.title = VariantLabel(runs, variants[v]);
    panel.x_label = "method";
    panel.y_label = "total cost";
    panel.x_categories = methods;
    std::vector<double> all_totals;
    for (std::size_t m = 0; m < methods.size(); ++m) {
      std::vector<double> totals;
      for (std::size_t r = 0; r < runs.rows(); ++r) {
        if (runs.Text(r, runs.Column("variant")) != variants[v] || runs.Text(r, runs.Column("method")) != methods[m] ||
            runs.Text(r, runs.Column("status")) != "ok") {
          continue;
        }
        if (const auto total = runs.OptionalNumber(r, runs.Column("total_cost"))) totals.push_back(*total);
      }
      all_totals.insert(all_totals.end(), totals.begin(), totals.end());
      // The x axis names the methods: no legend needed.
      AddBox(panel, "", PaletteColor(m), static_cast<double>(m + 1), totals);
    }
    panel.log_y = SpansDecades(all_totals);
    if (panel.log_y) panel.y_label = "total cost (log scale)";
    // Room beside the outer boxes: two lone points, which draw nothing.
    panel.series.push_back(
        {"", cv::Scalar(255, 255, 255), {0.4, kNan, static_cast<double>(methods.size()) + 0.6}, {kNan, kNan, kNan}});
    if (!panel.series.empty() && !panel.series.front().y.empty()) {
      const double y = panel.series.front().y.front();
      panel.series.back().y = {y, kNan, y};
    }
    DrawPanel(canvas, panel);
  }
  return canvas;
}

}  // namespace

std::vector<std::filesystem::path> DrawCampaignPlots(const std::filesystem::path& campaign_dir,
                                                     const FigureFormats& formats) {
  const TableFile report = TableFile::Read(campaign_dir / "report.csv");
  const TableFile runs = TableFile::Read(campaign_dir / "runs.csv");
  const std::filesystem::path dir = campaign_dir / "plots";
  std::vector<std::filesystem::path> files;
  const std::vector<std::string> paths = GridPaths(report);
  for (std::size_t i = 0; i < paths.size(); ++i) {
    // A zip group gets one figure, under its first path.
    const bool follows = std::any_of(paths.begin(), paths.begin() + static_cast<std::ptrdiff_t>(i),
                                     [&](const std::string& earlier) { return Coupled(report, earlier, paths[i]); });
    if (follows) continue;
    std::string name = paths[i];
    std::replace(name.begin(), name.end(), '.', '_');
    const auto written = SaveFigure(RatioFigure(report, paths, paths[i]), dir / ("ratio_vs_" + name), formats);
    files.insert(files.end(), written.begin(), written.end());
  }
  if (runs.rows() > 0) {
    const auto written = SaveFigure(BoxFigure(runs), dir / "boxes", formats);
    files.insert(files.end(), written.begin(), written.end());
  }
  return files;
}

}  // namespace tandem::render
