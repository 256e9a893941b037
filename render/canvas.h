#pragma once

#include <opencv2/core/types.hpp>

#include <string>
#include <variant>
#include <vector>

// A figure as a list of drawing operations, in pixels of a width x height
// page, origin top left. The charts draw into a Canvas; the back ends replay
// it: OpenCV for the PNG (raster.h), cairo for SVG and PDF (vector.h). One
// drawing, so the PNG and the SVG show the same data.
namespace tandem::render {

// Colours are OpenCV's BGR scalars, 0..255, as the palette gives them.
using Colour = cv::Scalar;

struct LineOp {
  std::vector<cv::Point2d> points;  // a polyline; two points for a line
  Colour colour;
  double width{1.0};
};
struct PolygonOp {
  std::vector<cv::Point2d> points;  // closed; may be concave
  Colour colour;
  double opacity{1.0};  // below 1: blended over what is beneath (a shaded band)
};
struct RectangleOp {
  cv::Rect2d rect;
  Colour colour;
  double width{0.0};  // 0: filled
};
struct CircleOp {
  cv::Point2d centre;
  double radius{};
  Colour colour;
  double width{0.0};  // 0: filled
};
struct TextOp {
  std::string text;    // UTF-8
  cv::Point2d origin;  // the left end of the baseline; for vertical text, its bottom end
  double size_px{};    // the font's em size
  Colour colour;
  bool bold{false};
  bool vertical{false};  // turned 90 degrees counter-clockwise, reading upwards
};
// Operations until the next ClipOp draw inside `rect` only; an empty rect
// ends the clip.
struct ClipOp {
  cv::Rect2d rect;
};

using DrawOp = std::variant<LineOp, PolygonOp, RectangleOp, CircleOp, TextOp, ClipOp>;

class Canvas {
 public:
  Canvas(int width, int height) : width_(width), height_(height) {}

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<DrawOp>& ops() const { return ops_; }

  void Line(cv::Point2d from, cv::Point2d to, const Colour& colour, double width = 1.0) {
    ops_.push_back(LineOp{{from, to}, colour, width});
  }
  void Polyline(std::vector<cv::Point2d> points, const Colour& colour, double width = 1.0) {
    if (points.size() > 1) ops_.push_back(LineOp{std::move(points), colour, width});
  }
  void Polygon(std::vector<cv::Point2d> points, const Colour& colour, double opacity = 1.0) {
    if (points.size() > 2) ops_.push_back(PolygonOp{std::move(points), colour, opacity});
  }
  void Rectangle(const cv::Rect2d& rect, const Colour& colour, double width) {
    ops_.push_back(RectangleOp{rect, colour, width});
  }
  void FillRectangle(const cv::Rect2d& rect, const Colour& colour) { ops_.push_back(RectangleOp{rect, colour, 0.0}); }
  void Circle(cv::Point2d centre, double radius, const Colour& colour, double width = 0.0) {
    ops_.push_back(CircleOp{centre, radius, colour, width});
  }
  void Text(TextOp text) { ops_.push_back(std::move(text)); }
  void ClipTo(const cv::Rect2d& rect) { ops_.push_back(ClipOp{rect}); }
  void EndClip() { ops_.push_back(ClipOp{}); }

 private:
  int width_;
  int height_;
  std::vector<DrawOp> ops_;
};

// The advance width and the height above the baseline of `text` in the
// figures' font (DejaVu Sans, fonts.h) at `size_px`: what layout measures
// with, identical for every back end.
cv::Size2d MeasureText(const std::string& text, double size_px, bool bold = false);

}  // namespace tandem::render
