#include "render/chart.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <tuple>

#include "core/palette.h"
#include "render/fonts.h"

namespace tandem::render {
namespace {

const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kGrey(110, 110, 110);
const cv::Scalar kGrid(225, 225, 225);
const cv::Scalar kWhite(255, 255, 255);

std::string TickLabel(double value, double step) {
  char buffer[32];
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, std::abs(value) < step * 1e-6 ? 0.0 : value);
  return buffer;
}

std::pair<double, double> Extent(const std::vector<Series>& series, bool x) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Series& s : series) {
    for (const auto* values : {&s.x, &s.y, &s.y_low, &s.y_high}) {
      if (x != (values == &s.x)) continue;
      for (double v : *values) {
        if (std::isfinite(v)) {
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
      }
    }
  }
  if (!std::isfinite(lo)) return {0.0, 1.0};
  if (hi - lo < 1e-9) {
    const double pad = std::max(1.0, std::abs(lo) * 0.1);
    return {lo - pad, hi + pad};
  }
  return {lo, hi};
}

// "^2" and "^-1" as Unicode superscripts ("m/s^2" -> "m/s²"), which the
// font has, so that units read as they should in every back end and in
// turned text.
std::string Superscripted(const std::string& text) {
  static const char* const kDigits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const bool minus = i + 2 < text.size() && text[i + 1] == '-';
    const std::size_t first = minus ? i + 2 : i + 1;
    if (text[i] != '^' || first >= text.size() || std::isdigit(static_cast<unsigned char>(text[first])) == 0) {
      out.push_back(text[i]);
      continue;
    }
    if (minus) out += "⁻";
    std::size_t end = first;
    while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end])) != 0) {
      out += kDigits[text[end] - '0'];
      ++end;
    }
    i = end - 1;
  }
  return out;
}

}  // namespace

double NiceStep(double range, int count) {
  const double raw = range / std::max(count, 1);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (raw <= m * power) return m * power;
  }
  return 10.0 * power;
}

Canvas NewCanvas(int width, int height) { return Canvas(width, height); }

void PutText(Canvas& canvas, const std::string& text, cv::Point origin, double scale, const cv::Scalar& color,
             int thickness) {
  canvas.Text({Superscripted(text), origin, scale * kPxPerScale, color, thickness >= 2});
}

void PutText(cv::Mat& image, const std::string& text, cv::Point origin, double scale, const cv::Scalar& color,
             int thickness) {
  DrawRasterText(image, Superscripted(text), origin, scale * kPxPerScale, color, thickness >= 2);
}

cv::Size TextSize(const std::string& text, double scale, int thickness) {
  const cv::Size2d size = MeasureText(Superscripted(text), scale * kPxPerScale, thickness >= 2);
  return {static_cast<int>(std::ceil(size.width)), static_cast<int>(std::ceil(size.height))};
}

Series Decimated(const Series& series, std::size_t buckets) {
  const std::size_t n = std::min(series.x.size(), series.y.size());
  if (buckets == 0 || n <= 2 * buckets) return series;
  Series out = series;
  out.x.clear();
  out.y.clear();
  out.y_low.clear();
  out.y_high.clear();
  out.steps = false;
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t begin = b * n / buckets;
    const std::size_t end = (b + 1) * n / buckets;
    double sum = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
    std::size_t count = 0;
    for (std::size_t i = begin; i < end; ++i) {
      if (!std::isfinite(series.y[i])) continue;
      sum += series.y[i];
      lo = std::min(lo, series.y[i]);
      hi = std::max(hi, series.y[i]);
      ++count;
    }
    out.x.push_back(0.5 * (series.x[begin] + series.x[end - 1]));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.y.push_back(count > 0 ? sum / static_cast<double>(count) : nan);
    out.y_low.push_back(count > 0 ? lo : nan);
    out.y_high.push_back(count > 0 ? hi : nan);
  }
  // The line is the mean over kTrendBuckets buckets around each one: a
  // single bucket's mean of an oscillation near the bucket's length beats
  // with it and draws a sawtooth that is not in the data.
  std::vector<double> sum(buckets + 1, 0.0), weight(buckets + 1, 0.0);
  for (std::size_t b = 0; b < buckets; ++b) {
    const bool finite = std::isfinite(out.y[b]);
    sum[b + 1] = sum[b] + (finite ? out.y[b] : 0.0);
    weight[b + 1] = weight[b] + (finite ? 1.0 : 0.0);
  }
  for (std::size_t b = 0; b < buckets; ++b) {
    if (!std::isfinite(out.y[b])) continue;
    const std::size_t from = b >= kTrendBuckets / 2 ? b - kTrendBuckets / 2 : 0;
    const std::size_t to = std::min(buckets, b + kTrendBuckets / 2 + 1);
    out.y[b] = (sum[to] - sum[from]) / (weight[to] - weight[from]);
  }
  return out;
}

void DrawHeading(Canvas& canvas, const std::string& text) {
  // A long heading shrinks to fit the page.
  double scale = 0.9;
  while (scale > 0.5 && TextSize(text, scale, 2).width > canvas.width() - 40) scale -= 0.05;
  PutText(canvas, text, {(canvas.width() - TextSize(text, scale, 2).width) / 2, 38}, scale, kBlack, 2);
}

namespace {

std::vector<cv::Rect> GridFrom(const Canvas& canvas, int rows, int columns, int top) {
  const int width = canvas.width() / columns;
  const int height = (canvas.height() - top) / rows;
  std::vector<cv::Rect> areas;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) areas.emplace_back(c * width, top + r * height, width, height);
  }
  return areas;
}

}  // namespace

std::vector<cv::Rect> Grid(const Canvas& canvas, int rows, int columns) { return GridFrom(canvas, rows, columns, 55); }

std::vector<cv::Rect> GridBelowLegend(const Canvas& canvas, int rows, int columns) {
  return GridFrom(canvas, rows, columns, kFigureLegendTop + kFigureLegendHeight);
}

cv::Rect PlotArea(const cv::Rect& area) {
  constexpr int kLeft = 95, kRight = 25, kTop = 40, kBottom = 62;
  return {area.x + kLeft, area.y + kTop, area.width - kLeft - kRight, area.height - kTop - kBottom};
}

cv::Scalar PaletteColor(std::size_t index) {
  const Rgb rgb = PaletteRgb(index);  // core/palette.h; OpenCV's order is BGR
  return {static_cast<double>(rgb.b), static_cast<double>(rgb.g), static_cast<double>(rgb.r)};
}

namespace {

// A panel's data range mapped onto its plot area.
struct Axes {
  cv::Rect plot;
  double x_lo{}, x_hi{}, y_lo{}, y_hi{};
  cv::Point2d ToPx(double x, double y) const {
    return cv::Point2d(plot.x + (x - x_lo) / (x_hi - x_lo) * plot.width,
                       plot.y + plot.height - (y - y_lo) / (y_hi - y_lo) * plot.height);
  }
};

Axes AxesOf(const Panel& panel) {
  Axes axes;
  axes.plot = PlotArea(panel.area);
  std::tie(axes.x_lo, axes.x_hi) = Extent(panel.series, true);
  std::tie(axes.y_lo, axes.y_hi) = panel.y_range.value_or(Extent(panel.series, false));
  const double y_pad = 0.06 * (axes.y_hi - axes.y_lo);
  if (!panel.y_range) {
    axes.y_lo -= y_pad;
    axes.y_hi += y_pad;
  }
  return axes;
}

// A power of ten as a tick label: 0.01 .. 10000 written out, 1e5 beyond.
std::string PowerLabel(double exponent) {
  const int k = static_cast<int>(std::lround(exponent));
  if (k >= -2 && k <= 4) return TickLabel(std::pow(10.0, k), std::pow(10.0, std::min(k, 0)));
  return "1e" + std::to_string(k);
}

void DrawGrid(Canvas& canvas, const Axes& a, const Panel& panel) {
  const cv::Rect& plot = a.plot;
  const bool categories = !panel.x_categories.empty();
  const double x_step =
      categories || panel.integer_x ? std::max(1.0, NiceStep(a.x_hi - a.x_lo, 8)) : NiceStep(a.x_hi - a.x_lo, 8);
  // On a log axis (y in log10 units), a tick per decade.
  const double y_step =
      panel.log_y ? std::max(1.0, std::round(NiceStep(a.y_hi - a.y_lo, 6))) : NiceStep(a.y_hi - a.y_lo, 6);
  for (double x = std::ceil(a.x_lo / x_step) * x_step; x <= a.x_hi + 1e-9; x += x_step) {
    const long index = std::lround(x);
    if (categories && (index < 1 || index > static_cast<long>(panel.x_categories.size()))) continue;
    const int px = static_cast<int>(std::lround(a.ToPx(x, a.y_lo).x));
    canvas.Line({1.0 * px, 1.0 * plot.y}, {1.0 * px, 1.0 * plot.y + plot.height}, kGrid);
    canvas.Line({1.0 * px, 1.0 * plot.y + plot.height}, {1.0 * px, plot.y + plot.height + 6.0}, kBlack);
    const std::string label =
        categories ? panel.x_categories[static_cast<std::size_t>(index - 1)] : TickLabel(x, x_step);
    const cv::Size size = TextSize(label, 0.5);
    PutText(canvas, label, {px - size.width / 2, plot.y + plot.height + 24}, 0.5, categories ? kBlack : kGrey);
  }
  for (double y = std::ceil(a.y_lo / y_step) * y_step; y <= a.y_hi + 1e-9; y += y_step) {
    const int py = static_cast<int>(std::lround(a.ToPx(a.x_lo, y).y));
    canvas.Line({1.0 * plot.x, 1.0 * py}, {1.0 * plot.x + plot.width, 1.0 * py}, kGrid);
    canvas.Line({plot.x - 6.0, 1.0 * py}, {1.0 * plot.x, 1.0 * py}, kBlack);
    const std::string label = panel.log_y ? PowerLabel(y) : TickLabel(y, y_step);
    const cv::Size size = TextSize(label, 0.5);
    PutText(canvas, label, {plot.x - 10 - size.width, py + 5}, 0.5, kGrey);
  }
  canvas.Rectangle(plot, kBlack, 1.0);
}

// The band of a decimated series, shaded and translucent so bands overlap
// legibly: one polygon per unbroken stretch, along the highs and back along
// the lows.
void DrawBand(Canvas& canvas, const Axes& a, const Series& s) {
  if (s.y_low.size() != s.x.size() || s.y_high.size() != s.x.size()) return;
  std::vector<cv::Point2d> highs, lows;
  auto flush = [&] {
    if (highs.size() > 1) {
      highs.insert(highs.end(), lows.rbegin(), lows.rend());
      canvas.Polygon(highs, s.color, 0.25);
    }
    highs.clear();
    lows.clear();
  };
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y_low[i]) || !std::isfinite(s.y_high[i])) {
      flush();
      continue;
    }
    highs.push_back(a.ToPx(s.x[i], s.y_high[i]));
    lows.push_back(a.ToPx(s.x[i], s.y_low[i]));
  }
  flush();
}

// A series' marks at a point: a cross, a dot or a ring.
void DrawMark(Canvas& canvas, const Series& s, const cv::Point2d& q) {
  if (s.crosses) {
    canvas.Line(q + cv::Point2d(-8, -8), q + cv::Point2d(8, 8), s.color, 3.0);
    canvas.Line(q + cv::Point2d(-8, 8), q + cv::Point2d(8, -8), s.color, 3.0);
  } else {
    canvas.Circle(q, s.rings ? 6.0 : 3.0, s.color, s.rings ? 2.0 : 0.0);
  }
}

// Series, drawn into the plot area only; a non-finite value breaks a line.
void DrawSeries(Canvas& canvas, const Axes& a, const std::vector<Series>& series) {
  canvas.ClipTo(a.plot);
  for (const Series& s : series) DrawBand(canvas, a, s);
  for (const Series& s : series) {
    std::vector<cv::Point2d> run;
    // A mark on the pixel of an earlier one of its series adds nothing to
    // see, only bytes: a long run's thousands of delays on one row.
    std::set<std::pair<long, long>> marked;
    auto flush = [&] {
      if (!s.markers) canvas.Polyline(run, s.color, s.thickness);
      run.clear();
    };
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i]) || !std::isfinite(s.x[i])) {
        flush();
        continue;
      }
      const cv::Point2d q = a.ToPx(s.x[i], s.y[i]);
      if (s.markers && marked.insert({std::lround(q.x), std::lround(q.y)}).second) DrawMark(canvas, s, q);
      // A step function holds its value until the next sample's x.
      if (s.steps && !run.empty()) run.push_back({q.x, run.back().y});
      run.push_back(q);
    }
    flush();
  }
  canvas.EndClip();
}

void DrawLabels(Canvas& canvas, const Panel& panel, const cv::Rect& plot) {
  PutText(canvas, panel.title, {plot.x, panel.area.y + 28}, 0.65, kBlack, 1);
  const cv::Size x_size = TextSize(panel.x_label, 0.55);
  PutText(canvas, panel.x_label, {plot.x + (plot.width - x_size.width) / 2, plot.y + plot.height + 50}, 0.55, kBlack);
  // The y label reads upwards, centred on the plot's height.
  const cv::Size y_size = TextSize(panel.y_label, 0.55);
  const double bottom = std::min<double>(plot.y + (plot.height + y_size.width) / 2.0, panel.area.y + panel.area.height);
  canvas.Text({Superscripted(panel.y_label),
               {panel.area.x + 8.0 + y_size.height, bottom},
               0.55 * kPxPerScale,
               kBlack,
               false,
               true});
}

// A legend entry's sample, 26 px wide from x, centred on y: the series'
// own mark (a cross, a dot or ring) or its line.
void DrawSample(Canvas& canvas, const Series& s, int x, int y) {
  if (s.markers && s.crosses) {
    canvas.Line(cv::Point2d(x + 7, y - 6), cv::Point2d(x + 19, y + 6), s.color, 3.0);
    canvas.Line(cv::Point2d(x + 7, y + 6), cv::Point2d(x + 19, y - 6), s.color, 3.0);
  } else if (s.markers) {
    canvas.Circle(cv::Point2d(x + 13, y), s.rings ? 6.0 : 4.0, s.color, s.rings ? 2.0 : 0.0);
  } else {
    canvas.Line(cv::Point2d(x, y), cv::Point2d(x + 26, y), s.color, s.thickness + 1.0);
  }
}

// The legend, inside the plot area, top right.
void DrawLegend(Canvas& canvas, const std::vector<Series>& series, const cv::Rect& plot) {
  std::vector<const Series*> labelled;
  for (const Series& s : series) {
    if (!s.label.empty()) labelled.push_back(&s);
  }
  if (labelled.empty()) return;
  int width = 0;
  for (const Series* s : labelled) width = std::max(width, TextSize(s->label, 0.5).width);
  const int row_height = 22;
  const cv::Rect box(plot.x + plot.width - width - 60, plot.y + 8, width + 50,
                     row_height * static_cast<int>(labelled.size()) + 8);
  if (box.x <= plot.x) return;
  canvas.ClipTo(plot);
  canvas.FillRectangle(box, kWhite);
  canvas.Rectangle(box, kGrey, 1.0);
  for (std::size_t i = 0; i < labelled.size(); ++i) {
    const int y = box.y + 4 + row_height * static_cast<int>(i) + row_height / 2;
    DrawSample(canvas, *labelled[i], box.x + 8, y);
    PutText(canvas, labelled[i]->label, {box.x + 40, y + 5}, 0.5, kBlack);
  }
  canvas.EndClip();
}

}  // namespace

bool SpansDecades(const std::vector<double>& values) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (double v : values) {
    if (!(v > 0.0) || !std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return hi > 0.0 && hi / lo >= 100.0;
}

cv::Rect DrawPanel(Canvas& canvas, const Panel& panel) {
  // A log axis is drawn as a linear one over log10 of the values.
  Panel shown = panel;
  if (panel.log_y) {
    auto log_of = [](double v) { return v > 0.0 ? std::log10(v) : std::numeric_limits<double>::quiet_NaN(); };
    for (Series& s : shown.series) {
      for (auto* values : {&s.y, &s.y_low, &s.y_high}) {
        for (double& v : *values) v = log_of(v);
      }
    }
    if (shown.y_range) shown.y_range = std::make_pair(log_of(shown.y_range->first), log_of(shown.y_range->second));
  }
  const Axes axes = AxesOf(shown);
  DrawGrid(canvas, axes, shown);
  DrawSeries(canvas, axes, shown.series);
  DrawLabels(canvas, shown, axes.plot);
  if (shown.legend) DrawLegend(canvas, shown.series, axes.plot);
  return axes.plot;
}

void DrawFigureLegend(Canvas& canvas, const std::vector<Series>& series) {
  std::vector<const Series*> entries;
  std::set<std::string> seen;
  for (const Series& s : series) {
    if (!s.label.empty() && seen.insert(s.label).second) entries.push_back(&s);
  }
  if (entries.empty()) return;
  constexpr int kGap = 28, kSample = 34;
  double scale = 0.55;
  // Each entry's width at a scale, measured once: a corridor's thousand
  // vehicles made measuring them again for every entry dropped take minutes.
  std::vector<int> widths;
  auto measure = [&](double at) {
    widths.clear();
    int width = 0;
    for (const Series* e : entries) {
      widths.push_back(kSample + TextSize(e->label, at).width + kGap);
      width += widths.back();
      // Beyond the canvas the rest cannot fit; no need to measure them.
      if (width > 4 * canvas.width()) break;
    }
    return width - kGap;
  };
  int width = measure(scale);
  while (scale > 0.35 && width > canvas.width() - 40) width = measure(scale -= 0.05);
  // A long platoon's hundred vehicles do not fit one row: the first ones
  // that do, and how many more there are.
  const std::size_t all = entries.size();
  entries.resize(widths.size());
  while (entries.size() > 1 && width > canvas.width() - 160) {
    width -= widths.back();
    widths.pop_back();
    entries.pop_back();
  }
  const std::string more = entries.size() < all ? "and " + std::to_string(all - entries.size()) + " more" : "";
  const int more_width = more.empty() ? 0 : kGap + TextSize(more, scale).width;
  int x = std::max(20, (canvas.width() - width - more_width) / 2);
  const int y = kFigureLegendTop + kFigureLegendHeight / 2;
  for (const Series* e : entries) {
    DrawSample(canvas, *e, x, y);
    PutText(canvas, e->label, {x + kSample, y + 5}, scale, kBlack);
    x += kSample + TextSize(e->label, scale).width + kGap;
  }
  if (!more.empty()) PutText(canvas, more, {x, y + 5}, scale, kGrey);
}

}  // namespace tandem::render
