#include "render/video.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

#include "core/errors.h"
#include "render/chart.h"

namespace tandem::render {
namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
constexpr double kVehicleWidthM = 1.9;
constexpr double kLaneWidthM = 3.2;
const cv::Scalar kRoad(200, 200, 200);
const cv::Scalar kGrass(228, 238, 226);
const cv::Scalar kInk(30, 30, 30);

struct View {
  double centre_x{}, centre_y{}, scale{};  // px per m
  cv::Point2d ToScreen(double x, double y) const {
    return {kWidth / 2.0 + (x - centre_x) * scale, kHeight / 2.0 - (y - centre_y) * scale};
  }
};

std::string Format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

// Where a node is at step k: a vehicle's SUMO position, or a base station.
std::map<std::string, cv::Point2d> NodePositions(const RunData& run, std::size_t k) {
  std::map<std::string, cv::Point2d> at;
  for (const VehicleTrace& t : run.vehicles) {
    if (k < t.x_m.size()) at[t.id] = {t.x_m[k], t.y_m[k]};
  }
  for (const BaseStationPosition& bs : run.base_stations) at[bs.id] = {bs.x_m, bs.y_m};
  return at;
}

void DrawVehicle(cv::Mat& frame, const View& view, const VehicleTrace& t, std::size_t k, const cv::Scalar& color) {
  // SUMO's angle: 0 is north, clockwise; the position is the front bumper.
  const double a = t.angle_deg[k] * CV_PI / 180.0;
  const cv::Point2d dir(std::sin(a), std::cos(a));
  const cv::Point2d side(dir.y, -dir.x);
  const cv::Point2d front(t.x_m[k], t.y_m[k]);
  const cv::Point2d back = front - dir * t.length_m;
  const cv::Point2d corners[4] = {front + side * (kVehicleWidthM / 2), front - side * (kVehicleWidthM / 2),
                                  back - side * (kVehicleWidthM / 2), back + side * (kVehicleWidthM / 2)};
  std::vector<cv::Point> polygon;
  for (const auto& c : corners) {
    const cv::Point2d s = view.ToScreen(c.x, c.y);
    polygon.emplace_back(static_cast<int>(std::lround(s.x)), static_cast<int>(std::lround(s.y)));
  }
  cv::fillConvexPoly(frame, polygon, color, cv::LINE_AA);
  cv::polylines(frame, polygon, true, kInk, 1, cv::LINE_AA);
  const cv::Point2d label = view.ToScreen((front.x + back.x) / 2, (front.y + back.y) / 2);
  PutText(frame, t.id, {static_cast<int>(label.x) - 10, static_cast<int>(label.y) - 14}, 0.5, kInk, 1);
}

// At most this many vehicles in the table; the rest are counted.
constexpr int kHudRows = 16;

void DrawHud(cv::Mat& frame, const RunData& run, std::size_t k) {
  const int vehicles = static_cast<int>(run.vehicles.size());
  const int rows = std::min(vehicles, kHudRows) + (vehicles > kHudRows ? 1 : 0);
  cv::rectangle(frame, {10, 10}, {400, 84 + 22 * rows}, {255, 255, 255}, cv::FILLED);
  cv::rectangle(frame, {10, 10}, {400, 84 + 22 * rows}, {120, 120, 120}, 1);
  PutText(frame, run.scenario + " / " + run.method, {20, 32}, 0.55, kInk, 1);
  const double t = k < run.vehicles.front().time_s.size() ? run.vehicles.front().time_s[k] : 0.0;
  PutText(frame, Format("t = %6.1f s", t) + "   k = " + std::to_string(k) + " / " + std::to_string(run.steps), {20, 54},
          0.5, kInk, 1);
  PutText(frame, "vehicle  speed [m/s]   gap [m]   age [steps]", {20, 76}, 0.45, {90, 90, 90}, 1);
  if (vehicles > kHudRows) {
    PutText(frame, "... and " + std::to_string(vehicles - kHudRows) + " more", {20, 98 + 22 * kHudRows}, 0.45,
            {90, 90, 90}, 1);
  }
  for (int v = 0; v < std::min(vehicles, kHudRows); ++v) {
    const VehicleTrace& tr = run.vehicles[static_cast<std::size_t>(v)];
    std::string line = tr.id;
    line.resize(8, ' ');
    line += Format("%8.1f", tr.speed_mps[k]);
    line += std::isnan(tr.gap_m[k]) ? "           -" : Format("%12.1f", tr.gap_m[k]);
    line += std::isnan(tr.info_age[k]) ? "         -" : Format("%10.0f", tr.info_age[k]);
    PutText(frame, line, {20, 98 + 22 * v}, 0.45, PaletteColor(static_cast<std::size_t>(v)), 1);
  }
}

void DrawStripChart(cv::Mat& frame, const RunData& run, std::size_t k) {
  const cv::Rect box(kWidth - 430, kHeight - 200, 420, 190);
  cv::rectangle(frame, box, {255, 255, 255}, cv::FILLED);
  cv::rectangle(frame, box, {120, 120, 120}, 1);
  PutText(frame, "gaps [m], last 100 steps", {box.x + 8, box.y + 18}, 0.45, kInk, 1);
  const cv::Rect plot(box.x + 35, box.y + 28, box.width - 45, box.height - 40);
  double lo = 1e9, hi = -1e9;
  for (const VehicleTrace& t : run.vehicles) {
    for (double g : t.gap_m) {
      if (!std::isnan(g)) {
        lo = std::min(lo, g);
        hi = std::max(hi, g);
      }
    }
  }
  if (lo > hi) return;
  if (hi - lo < 1.0) hi = lo + 1.0;
  PutText(frame, Format("%.0f", hi), {box.x + 4, plot.y + 8}, 0.4, {90, 90, 90}, 1);
  PutText(frame, Format("%.0f", lo), {box.x + 4, plot.y + plot.height}, 0.4, {90, 90, 90}, 1);
  cv::rectangle(frame, plot, {200, 200, 200}, 1);
  const std::size_t window = 100;
  const std::size_t first = k >= window ? k - window : 0;
  cv::Mat inside = frame(plot);
  for (std::size_t v = 0; v < run.vehicles.size(); ++v) {
    const VehicleTrace& t = run.vehicles[v];
    if (t.leader) continue;
    std::vector<cv::Point> line;
    for (std::size_t i = first; i <= k && i < t.gap_m.size(); ++i) {
      const double x = static_cast<double>(i - first) / window * plot.width;
      const double y = plot.height - (t.gap_m[i] - lo) / (hi - lo) * plot.height;
      line.emplace_back(static_cast<int>(x), static_cast<int>(y));
    }
    if (line.size() > 1) cv::polylines(inside, line, false, PaletteColor(v), 2, cv::LINE_AA);
  }
}

double PlatoonExtent(const RunData& run) {
  double extent = 0.0;
  const VehicleTrace& a = run.vehicles.front();
  const VehicleTrace& b = run.vehicles.back();
  for (std::size_t k = 0; k < a.x_m.size(); ++k) {
    extent = std::max(extent, std::hypot(a.x_m[k] - b.x_m[k], a.y_m[k] - b.y_m[k]));
  }
  return extent;
}

// The road: every vehicle's path over the run, a lane wide.
void DrawRoad(cv::Mat& frame, const View& view, const RunData& run) {
  const int road_px = std::max(3, static_cast<int>(kLaneWidthM * view.scale));
  for (const VehicleTrace& t : run.vehicles) {
    std::vector<cv::Point> path;
    for (std::size_t i = 0; i < t.x_m.size(); i += 2) {
      const cv::Point2d s = view.ToScreen(t.x_m[i], t.y_m[i]);
      if (s.x > -kWidth && s.x < 2 * kWidth && s.y > -kHeight && s.y < 2 * kHeight) {
        path.emplace_back(static_cast<int>(s.x), static_cast<int>(s.y));
      } else if (!path.empty()) {
        cv::polylines(frame, path, false, kRoad, road_px, cv::LINE_AA);
        path.clear();
      }
    }
    if (path.size() > 1) cv::polylines(frame, path, false, kRoad, road_px, cv::LINE_AA);
  }
}

// Packets in flight: a hop lights its link while it is active.
void DrawHops(cv::Mat& frame, const RunData& run, std::size_t k, const std::map<std::string, cv::Point2d>& drawn) {
  const cv::Scalar lit(0, 140, 255);
  const int step = static_cast<int>(k);
  for (const HopRow& hop : run.hops) {
    if (step < hop.start_step || step >= hop.start_step + hop.attempts) continue;
    const auto arrow = hop.link.find("->");
    const auto from = drawn.find(hop.link.substr(0, arrow));
    const auto to = drawn.find(hop.link.substr(arrow + 2));
    if (from == drawn.end() || to == drawn.end()) continue;
    const cv::Point2d a = from->second;
    const cv::Point2d b = to->second;
    cv::line(frame, a, b, lit, 2, cv::LINE_AA);
    // An active step without the success is a failed attempt.
    const bool success = hop.success_step && *hop.success_step == step;
    const cv::Point2d mid = (a + b) * 0.5;
    if (success) {
      cv::circle(frame, b, 9, {60, 170, 60}, 3, cv::LINE_AA);
    } else {
      cv::line(frame, mid + cv::Point2d(-7, -7), mid + cv::Point2d(7, 7), {40, 40, 220}, 3, cv::LINE_AA);
      cv::line(frame, mid + cv::Point2d(-7, 7), mid + cv::Point2d(7, -7), {40, 40, 220}, 3, cv::LINE_AA);
    }
  }
}

void DrawBaseStations(cv::Mat& frame, const View& view, const RunData& run,
                      const std::map<std::string, cv::Point2d>& drawn) {
  std::size_t index = 0;
  for (const BaseStationPosition& bs : run.base_stations) {
    const std::size_t cell = index++;
    const cv::Point2d s = view.ToScreen(bs.x_m, bs.y_m);
    const bool visible = s.x >= 20 && s.x <= kWidth - 20 && s.y >= 20 && s.y <= kHeight - 20;
    const cv::Point2d at = drawn.at(bs.id);
    const cv::Point p(static_cast<int>(at.x), static_cast<int>(at.y));
    const std::vector<cv::Point> mast = {{p.x, p.y - 16}, {p.x - 11, p.y + 10}, {p.x + 11, p.y + 10}};
    // Under serving cells, in its cell's colour: the colour of the vehicles it serves.
    const cv::Scalar ink = run.attachments.empty() ? cv::Scalar(80, 80, 80) : PaletteColor(cell);
    cv::fillConvexPoly(frame, mast, visible ? ink : ink * 0.5 + cv::Scalar(160, 160, 160) * 0.5, cv::LINE_AA);
    const double km = std::hypot(bs.x_m - view.centre_x, bs.y_m - view.centre_y) / 1000.0;
    const std::string label = bs.id + (visible ? "" : Format(" (%.1f km away)", km));
    cv::rectangle(frame, {p.x + 13, p.y - 10}, {p.x + 17 + 9 * static_cast<int>(label.size()), p.y + 9}, kGrass,
                  cv::FILLED);
    PutText(frame, label, {p.x + 14, p.y + 4}, 0.5, kInk, 1);
  }
}

// Each vehicle's serving cell over the run (handovers.csv): its first
// attachment, then each handover, as (step, cell) in order.
using ServingCells = std::map<std::string, std::vector<std::pair<int, std::string>>>;

ServingCells ServingCellsOf(const RunData& run) {
  ServingCells serving;
  for (const AttachmentRow& row : run.attachments) serving[row.vehicle].push_back({row.step, row.to});
  return serving;
}

// The colour of the cell serving `vehicle` at step k; grey while a
// handover has its radio down; nothing without serving cells.
std::optional<cv::Scalar> CellColour(const RunData& run, const ServingCells& serving, const std::string& vehicle,
                                     std::size_t k) {
  const auto found = serving.find(vehicle);
  if (found == serving.end()) return std::nullopt;
  const int step = static_cast<int>(k);
  const std::pair<int, std::string>* now = nullptr;
  for (const auto& change : found->second) {
    if (change.first <= step) now = &change;
  }
  if (now == nullptr) return std::nullopt;
  if (now != &found->second.front() && step < now->first + run.interruption_steps) return cv::Scalar(150, 150, 150);
  std::size_t index = 0;
  for (const BaseStationPosition& bs : run.base_stations) {
    if (bs.id == now->second) return PaletteColor(index);
    ++index;
  }
  return std::nullopt;
}

cv::Mat DrawFrame(const RunData& run, const ServingCells& serving, View view, std::size_t k) {
  double cx = 0.0, cy = 0.0;
  for (const VehicleTrace& t : run.vehicles) {
    cx += t.x_m[k];
    cy += t.y_m[k];
  }
  view.centre_x = cx / static_cast<double>(run.vehicles.size());
  view.centre_y = cy / static_cast<double>(run.vehicles.size());
  cv::Mat frame(kHeight, kWidth, CV_8UC3, kGrass);
  DrawRoad(frame, view, run);
  // Base stations on screen, or at the edge towards them when off it;
  // links end where the station is drawn.
  std::map<std::string, cv::Point2d> drawn;
  for (const auto& [id, p] : NodePositions(run, k)) drawn[id] = view.ToScreen(p.x, p.y);
  for (const BaseStationPosition& bs : run.base_stations) {
    const cv::Point2d s = drawn[bs.id];
    drawn[bs.id] = {std::clamp(s.x, 30.0, kWidth - 30.0), std::clamp(s.y, 30.0, kHeight - 30.0)};
  }
  DrawHops(frame, run, k, drawn);
  DrawBaseStations(frame, view, run, drawn);
  // Under serving cells a vehicle takes its cell's colour (and the base
  // station's label says which cell is which).
  for (std::size_t v = 0; v < run.vehicles.size(); ++v) {
    const VehicleTrace& t = run.vehicles[v];
    // Off screen, nothing to draw: a corridor's thousand labels would cost
    // most of the video's time.
    const cv::Point2d on_screen = view.ToScreen(t.x_m[k], t.y_m[k]);
    if (on_screen.x < -60 || on_screen.x > kWidth + 60 || on_screen.y < -60 || on_screen.y > kHeight + 60) continue;
    const std::optional<cv::Scalar> cell = CellColour(run, serving, t.id, k);
    DrawVehicle(frame, view, t, k, cell.value_or(PaletteColor(v)));
    // A disc in the cell's colour, seen at any zoom.
    if (cell) {
      const cv::Point2d at = view.ToScreen(t.x_m[k], t.y_m[k]);
      cv::circle(frame, at, 6, *cell, cv::FILLED, cv::LINE_AA);
      cv::circle(frame, at, 6, kInk, 1, cv::LINE_AA);
    }
  }
  DrawHud(frame, run, k);
  DrawStripChart(frame, run, k);
  PutText(frame,
          std::string("packets: orange link = hop active, green ring = delivered, red x = failed attempt") +
              (serving.empty() ? "" : "; vehicle colour = its serving cell (grey: handing over)"),
          {10, kHeight - 14}, 0.45, kInk, 1);
  const int bar = static_cast<int>(10.0 * view.scale);
  cv::line(frame, {10, kHeight - 40}, {10 + bar, kHeight - 40}, kInk, 3);
  PutText(frame, "10 m", {18 + bar, kHeight - 35}, 0.45, kInk, 1);
  return frame;
}

}  // namespace

std::string RenderVideo(const RunData& run, const std::filesystem::path& file,
                        const std::function<void(std::size_t, std::size_t)>& progress) {
  if (run.vehicles.empty()) throw InputError(run.dir.string() + "/steps.csv: no vehicles to draw");
  std::filesystem::create_directories(file.parent_path());
  // H.264 ('avc1', through OpenCV's FFmpeg backend and libx264) plays in
  // browsers; MPEG-4 Part 2 ('mp4v') is the fallback where it is missing.
  // Encoded beside its place and renamed once whole: an interrupted render
  // leaves the earlier video as it was (FFmpeg picks the container by the
  // name's ending, hence .partial.mp4).
  const std::filesystem::path partial = file.parent_path() / (file.stem().string() + ".partial.mp4");
  std::string codec = "h264";
  cv::VideoWriter writer(partial.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), kVideoFps,
                         {kWidth, kHeight});
  if (!writer.isOpened()) {
    codec = "mpeg4";
    writer.open(partial.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), kVideoFps,
                {kWidth, kHeight});
  }
  if (!writer.isOpened()) throw RuntimeFailure("OpenCV cannot write " + file.string() + " (no FFmpeg MP4 encoder?)");
  // The scale fits the longest platoon, with room around it.
  View view;
  view.scale = std::clamp((kWidth - 260.0) / (PlatoonExtent(run) + 60.0), 1.5, 12.0);
  const std::size_t frames = run.vehicles.front().x_m.size();
  const ServingCells serving = ServingCellsOf(run);
  for (std::size_t k = 0; k < frames; ++k) {
    writer.write(DrawFrame(run, serving, view, k));
    if (progress) progress(k + 1, frames);
  }
  writer.release();
  std::error_code error;
  std::filesystem::rename(partial, file, error);
  if (error) throw RuntimeFailure("cannot write " + file.string() + ": " + error.message());
  return codec;
}

}  // namespace tandem::render
