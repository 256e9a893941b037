#include "render/raster.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "render/fonts.h"

namespace tandem::render {
namespace {

cv::Point Px(const cv::Point2d& p, const cv::Point& offset) {
  return {static_cast<int>(std::lround(p.x)) - offset.x, static_cast<int>(std::lround(p.y)) - offset.y};
}

int Thickness(double width) { return std::max(1, static_cast<int>(std::lround(width))); }

// Replays the operations into `target`, a view of the page whose top left is
// `offset` on the page: clipping is drawing into a view.
class Painter {
 public:
  explicit Painter(cv::Mat& page) : page_(page), target_(page) {}

  void operator()(const LineOp& op) {
    std::vector<cv::Point> points;
    for (const cv::Point2d& p : op.points) points.push_back(Px(p, offset_));
    cv::polylines(target_, points, false, op.colour, Thickness(op.width), cv::LINE_AA);
  }
  void operator()(const PolygonOp& op) {
    std::vector<cv::Point> points;
    for (const cv::Point2d& p : op.points) points.push_back(Px(p, offset_));
    if (op.opacity >= 1.0) {
      cv::fillPoly(target_, std::vector<std::vector<cv::Point>>{points}, op.colour, cv::LINE_AA);
      return;
    }
    // Blended over what is beneath, within the polygon's bounding box only.
    const cv::Rect box = cv::boundingRect(points) & cv::Rect(0, 0, target_.cols, target_.rows);
    if (box.empty()) return;
    cv::Mat beneath = target_(box);
    cv::Mat overlay = beneath.clone();
    for (cv::Point& p : points) p -= box.tl();
    cv::fillPoly(overlay, std::vector<std::vector<cv::Point>>{points}, op.colour, cv::LINE_AA);
    cv::addWeighted(overlay, op.opacity, beneath, 1.0 - op.opacity, 0.0, beneath);
  }
  void operator()(const RectangleOp& op) {
    const cv::Point from = Px(op.rect.tl(), offset_);
    const cv::Point to = Px(op.rect.br(), offset_);
    if (op.width <= 0.0) {
      cv::rectangle(target_, from, to, op.colour, cv::FILLED);
    } else {
      cv::rectangle(target_, from, to, op.colour, Thickness(op.width), cv::LINE_AA);
    }
  }
  void operator()(const CircleOp& op) {
    const int radius = std::max(1, static_cast<int>(std::lround(op.radius)));
    cv::circle(target_, Px(op.centre, offset_), radius, op.colour, op.width <= 0.0 ? cv::FILLED : Thickness(op.width),
               cv::LINE_AA);
  }
  void operator()(const TextOp& op) {
    if (!op.vertical) {
      DrawRasterText(target_, op.text, Px(op.origin, offset_), op.size_px, op.colour, op.bold);
      return;
    }
    // Vertical text: the page region under it is turned clockwise, the text
    // drawn along it, and the region turned back.
    const cv::Size2d size = MeasureText(op.text, op.size_px, op.bold);
    const int descent = static_cast<int>(std::ceil(0.3 * op.size_px));
    const cv::Point base = Px(op.origin, offset_);
    const cv::Rect region = cv::Rect(
        base.x - static_cast<int>(std::ceil(size.height)) - 1, base.y - static_cast<int>(std::ceil(size.width)),
        static_cast<int>(std::ceil(size.height)) + descent + 1, static_cast<int>(std::ceil(size.width)));
    if ((region & cv::Rect(0, 0, target_.cols, target_.rows)) != region) return;
    cv::Mat strip;
    cv::rotate(target_(region), strip, cv::ROTATE_90_CLOCKWISE);
    DrawRasterText(strip, op.text, {0, region.width - descent}, op.size_px, op.colour, op.bold);
    cv::Mat turned;
    cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
    turned.copyTo(target_(region));
  }
  void operator()(const ClipOp& op) {
    const cv::Rect rect(Px(op.rect.tl(), {}), Px(op.rect.br(), {}));
    const cv::Rect clip = rect & cv::Rect(0, 0, page_.cols, page_.rows);
    if (op.rect.area() <= 0.0 || clip.empty()) {
      target_ = page_;
      offset_ = {};
      return;
    }
    target_ = page_(clip);
    offset_ = clip.tl();
  }

 private:
  cv::Mat& page_;
  cv::Mat target_;
  cv::Point offset_{};
};

}  // namespace

cv::Mat Rasterize(const Canvas& canvas) {
  cv::Mat page(canvas.height(), canvas.width(), CV_8UC3, cv::Scalar(255, 255, 255));
  Painter painter(page);
  for (const DrawOp& op : canvas.ops()) std::visit(painter, op);
  return page;
}

}  // namespace tandem::render
