// Not a benchmark: draws the corridor bench's scaling figure from its JSON
// (docs/benchmarks.md, "Corridor"):
//   tandem_plot_corridor_scaling bench/results/corridor.json docs/img/corridor_scaling
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "render/chart.h"
#include "render/figure_file.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s CORRIDOR_JSON OUT_STEM\n", argv[0]);
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "%s: cannot read\n", argv[1]);
    return 2;
  }
  const nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
  if (json.is_discarded() || !json.contains("benchmarks")) {
    std::fprintf(stderr, "%s: not Google Benchmark JSON\n", argv[1]);
    return 2;
  }
  // cells -> (vehicles, figure) for the scaling runs.
  std::map<int, std::vector<std::pair<double, double>>> rtf, step_ms;
  for (const auto& b : json.at("benchmarks")) {
    if (b.value("name", "").rfind("BM_CorridorScaling/", 0) != 0) continue;
    const int cells = static_cast<int>(b.at("cells").get<double>());
    rtf[cells].push_back({b.at("vehicles").get<double>(), b.at("real_time_factor").get<double>()});
    step_ms[cells].push_back({b.at("vehicles").get<double>(), b.at("ms_per_step").get<double>()});
  }
  if (rtf.empty()) {
    std::fprintf(stderr, "%s: no BM_CorridorScaling results\n", argv[1]);
    return 2;
  }
  using namespace tandem::render;
  Canvas canvas = NewCanvas();
  DrawHeading(canvas, "A corridor of cells: speed by vehicles and cells (predicted, 2 threads, 60 steps)");
  Panel left, right;
  left.title = "real-time factor";
  left.x_label = "vehicles";
  left.y_label = "simulated time / wall time";
  left.log_y = true;
  right.title = "wall time per step";
  right.x_label = "vehicles";
  right.y_label = "ms";
  right.legend = false;
  std::size_t colour = 0;
  for (const auto& [cells, points] : rtf) {
    Series a{std::to_string(cells) + (cells == 1 ? " cell" : " cells"), PaletteColor(colour), {}, {}};
    Series b = a;
    for (const auto& [v, f] : points) {
      a.x.push_back(v);
      a.y.push_back(f);
    }
    for (const auto& [v, ms] : step_ms.at(cells)) {
      b.x.push_back(v);
      b.y.push_back(ms);
    }
    left.series.push_back(a);
    right.series.push_back(b);
    ++colour;
  }
  // Real time: a factor of 1, one step of 0.3 s.
  left.series.push_back({"real time", {150, 150, 150}, {100, 1000}, {1, 1}, false, false, 1});
  right.series.push_back({"", {150, 150, 150}, {100, 1000}, {300, 300}, false, false, 1});
  const std::vector<cv::Rect> grid = Grid(canvas, 1, 2);
  left.area = grid[0];
  right.area = grid[1];
  DrawPanel(canvas, left);
  DrawPanel(canvas, right);
  for (const auto& file : SaveFigure(canvas, argv[2], {})) std::printf("%s\n", file.c_str());
  return 0;
}
