#pragma once

#include "render/canvas.h"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

// Charts drawn into a Canvas (canvas.h), which the back ends turn into PNG,
// SVG and PDF: panels with axes, ticks, grid, units, a legend and
// antialiased lines. Series are drawn into the panel's plot area only, and
// the legend sits inside it, so no series colour lands outside.
namespace tandem::render {

struct Series {
  std::string label;
  cv::Scalar color;
  std::vector<double> x;
  std::vector<double> y;  // NaN breaks the line
  bool markers{false};    // dots instead of a line
  bool rings{false};      // with markers: open circles, larger, so dots show through
  int thickness{2};
  bool crosses{false};  // with markers: crosses (events such as collisions)
  bool steps{false};    // a step function: each value holds until the next x
  // A shaded band from y_low to y_high (same x), drawn under the line: the
  // range of a decimated series within each bucket.
  std::vector<double> y_low{};
  std::vector<double> y_high{};
};

// A long series reduced to `buckets` points: each bucket's minimum and
// maximum as the band, and as the line the mean over kTrendBuckets buckets
// around it (a trend that does not alias an oscillation). Short series are
// returned as they are.
constexpr std::size_t kTrendBuckets = 8;
Series Decimated(const Series& series, std::size_t buckets);

struct Panel {
  cv::Rect area;  // the whole panel on the canvas, margins included
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<Series> series;
  std::optional<std::pair<double, double>> y_range;
  bool integer_x{false};  // x ticks on whole numbers only (positions in a platoon)
  // Named categories at x = 1..n (methods in a box plot): the x ticks carry
  // the names instead of numbers.
  std::vector<std::string> x_categories{};
  // A log10 y axis, ticks at powers of ten, for values that span decades;
  // values <= 0 are not drawn.
  bool log_y{false};
  // The panel's own legend, inside its plot area. Off where the figure has
  // one shared legend (DrawFigureLegend).
  bool legend{true};
};

// The band below the heading that a figure's shared legend takes.
constexpr int kFigureLegendTop = 52;
constexpr int kFigureLegendHeight = 30;

// One legend for a whole figure, in a row below the heading: every label
// of `series` once, in order, with its line or marker. Draw the panels with
// `legend = false` and the grid with GridBelowLegend.
void DrawFigureLegend(Canvas& canvas, const std::vector<Series>& series);

// True when the positive values span at least two decades, where a linear
// axis would flatten the small ones to a line at zero.
bool SpansDecades(const std::vector<double>& values);

constexpr int kCanvasWidth = 1600;
constexpr int kCanvasHeight = 900;

Canvas NewCanvas(int width = kCanvasWidth, int height = kCanvasHeight);
void DrawHeading(Canvas& canvas, const std::string& text);
// Draws the panel and returns its plot area (inside the axes).
cv::Rect DrawPanel(Canvas& canvas, const Panel& panel);
// The plot area DrawPanel uses for a panel area.
cv::Rect PlotArea(const cv::Rect& area);
// Distinct, colour-blind-friendly colours (Okabe-Ito), in BGR.
cv::Scalar PaletteColor(std::size_t index);
// Panel areas of a rows x columns grid below the heading.
std::vector<cv::Rect> Grid(const Canvas& canvas, int rows, int columns);
// The same grid, below a shared legend's band.
std::vector<cv::Rect> GridBelowLegend(const Canvas& canvas, int rows, int columns);
// Text in the figures' font at `scale` (kPxPerScale pixels to the em),
// bold from thickness 2. "^2" (or "^-1") is drawn as a superscript, so
// "m/s^2" reads as it should.
constexpr double kPxPerScale = 28.0;
void PutText(Canvas& canvas, const std::string& text, cv::Point origin, double scale, const cv::Scalar& color,
             int thickness = 1);
// The same text drawn straight into an image (the video's frames).
void PutText(cv::Mat& image, const std::string& text, cv::Point origin, double scale, const cv::Scalar& color,
             int thickness = 1);
// The width and height PutText takes for the text.
cv::Size TextSize(const std::string& text, double scale, int thickness = 1);
// A tick step of 1, 2 or 5 times a power of ten giving about `count` ticks.
double NiceStep(double range, int count);

}  // namespace tandem::render
