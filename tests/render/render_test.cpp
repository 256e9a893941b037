// Rendering a committed fixture run folder (tests/data/render_run, 12 steps
// of a three-vehicle platoon under the predicted method).
#include "render/render.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "render/campaign_plots.h"
#include "render/chart.h"
#include "render/plots.h"
#include "render/raster.h"
#include "render/results_table.h"
#include "render/vector.h"
#include "test_support.h"

namespace tandem::render {
namespace {

std::filesystem::path FixtureCopy(const std::string& name) {
  const auto dir = testing::FreshDir(name);
  for (const auto& entry : std::filesystem::directory_iterator(testing::SourceDir() / "tests/data/render_run")) {
    std::filesystem::copy_file(entry.path(), dir / entry.path().filename());
  }
  return dir;
}

class RenderedFixture : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs each test in its own process, in parallel: one folder each.
    dir_ = FixtureCopy("render_fixture_" + std::to_string(::getpid()));
    result_ = RenderFolder(dir_);
  }
  static std::filesystem::path dir_;
  static RenderResult result_;
};
std::filesystem::path RenderedFixture::dir_;
RenderResult RenderedFixture::result_;

TEST_F(RenderedFixture, WritesEveryPlotAtLeast1600By900) {
  for (const char* name : {"fig3.png", "speed_gap.png", "delays.png", "schedule.png", "results_table.png"}) {
    const cv::Mat image = cv::imread((dir_ / "plots" / name).string());
    ASSERT_FALSE(image.empty()) << name;
    EXPECT_GE(image.cols, 1600) << name;
    EXPECT_GE(image.rows, 900) << name;
  }
}

// Each figure also as SVG, well-formed XML (xmllint, Debian's
// libxml2-utils) at the PNG's size, and as PDF; and the same figure gives
// the same bytes when drawn again.
TEST_F(RenderedFixture, EveryFigureIsAlsoAValidSvgAndAPdf) {
  EXPECT_EQ(result_.plots.size(), 3 * result_.figures) << "PNG, SVG and PDF of each";
  for (const char* name : {"fig3", "speed_gap", "delays", "schedule", "results_table"}) {
    const auto svg = dir_ / "plots" / (std::string(name) + ".svg");
    const auto checked = testing::RunCommand("xmllint --noout " + svg.string() + " 2>&1");
    EXPECT_EQ(checked.exit_code, 0) << svg << ": " << checked.output;
    std::ifstream in(svg);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("width=\"1600px\" height=\"900px\""), std::string::npos) << svg;
    std::ifstream pdf(dir_ / "plots" / (std::string(name) + ".pdf"), std::ios::binary);
    std::string head(5, '\0');
    pdf.read(head.data(), 5);
    EXPECT_EQ(head, "%PDF-") << name;
  }
  const RunData run = ReadRun(dir_);
  const Canvas figure = PlotFigure3({run});
  EXPECT_TRUE(DrawVector(figure, VectorFormat::kSvg) == DrawVector(figure, VectorFormat::kSvg));
  const std::string pdf = DrawVector(figure, VectorFormat::kPdf);
  EXPECT_TRUE(pdf == DrawVector(figure, VectorFormat::kPdf)) << "no creation date, no clock";
  EXPECT_EQ(pdf.find("CreationDate"), std::string::npos);
}

TEST(Render, FormatsAreAListOfPngSvgAndPdf) {
  const auto some = ParseFigureFormats("pdf,png");
  ASSERT_TRUE(some);
  EXPECT_TRUE(some->png && some->pdf && !some->svg);
  EXPECT_EQ(FigureFormatsText(*some), "png,pdf");
  EXPECT_FALSE(ParseFigureFormats(""));
  EXPECT_FALSE(ParseFigureFormats("png,jpg"));
  EXPECT_FALSE(ParseFigureFormats("png,"));
}

// The results table beside its image: exact numbers in CSV, four
// significant digits in Markdown and LaTeX (booktabs), and every file
// listed for the run folder's manifest.
TEST_F(RenderedFixture, TheResultsTableIsAlsoCsvMarkdownAndLatex) {
  ASSERT_EQ(result_.tables.size(), 3u);
  const std::string csv = testing::ReadFile(dir_ / "plots" / "results_table.csv");
  const std::string md = testing::ReadFile(dir_ / "plots" / "results_table.md");
  const std::string tex = testing::ReadFile(dir_ / "plots" / "results_table.tex");
  EXPECT_EQ(csv.rfind("method,source,", 0), 0u) << csv;
  EXPECT_NE(csv.find("total,state only,collisions\n"), std::string::npos) << csv;
  EXPECT_NE(md.find("|---|"), std::string::npos) << md;
  EXPECT_NE(md.find("| Tandem "), std::string::npos) << md;
  for (const char* rule : {"\\toprule", "\\midrule", "\\bottomrule", "\\end{tabular}"}) {
    EXPECT_NE(tex.find(rule), std::string::npos) << rule << "\n" << tex;
  }
}

// A swing with a 6 s period, 2000 steps of 0.3 s, in 120 buckets of 5 s:
// single-bucket means beat with it into a sawtooth of about 0.19 of the
// amplitude; the 8-bucket trend stays near the true mean of 0 (about 0.04),
// and the band keeps the swing.
TEST(Render, ALongOscillationDecimatesToItsBandAndAFlatTrend) {
  Series swing{"v", PaletteColor(0), {}, {}};
  for (int k = 0; k < 2000; ++k) {
    swing.x.push_back(0.3 * k);
    swing.y.push_back(std::sin(2.0 * M_PI * 0.3 * k / 6.0 + 0.3));
  }
  const Series decimated = Decimated(swing, 120);
  ASSERT_EQ(decimated.y.size(), 120u);
  double trend = 0.0, low = 0.0, high = 0.0;
  for (std::size_t b = 0; b < decimated.y.size(); ++b) {
    trend = std::max(trend, std::abs(decimated.y[b]));
    low = std::min(low, decimated.y_low[b]);
    high = std::max(high, decimated.y_high[b]);
  }
  EXPECT_LT(trend, 0.1);
  EXPECT_LT(low, -0.95);
  EXPECT_GT(high, 0.95);
}

TEST(Render, NumbersKeepFourSignificantDigitsAndNeverAnExponent) {
  EXPECT_EQ(FormatSignificant(2275.678, 4), "2276");
  EXPECT_EQ(FormatSignificant(23073912.66, 4), "23073913");
  EXPECT_EQ(FormatSignificant(50.2576, 4), "50.26");
  EXPECT_EQ(FormatSignificant(0.08352, 4), "0.08352");
  EXPECT_EQ(FormatSignificant(0.0, 4), "0.000");
  EXPECT_EQ(FormatSignificant(5.97e-26, 4), "0.000") << "round-off is zero";
  EXPECT_EQ(FormatSignificant(-13.285, 4), "-13.29");
  EXPECT_EQ(FormatSignificant(std::nan(""), 4), "-");
}

// Every series colour appears inside the plot areas, and no series colour
// appears outside them but in the figure's shared legend below the heading.
TEST_F(RenderedFixture, SeriesStayInsideTheirPlotAreas) {
  const cv::Mat image = cv::imread((dir_ / "plots" / "speed_gap.png").string());
  ASSERT_FALSE(image.empty());
  const Canvas blank = NewCanvas();
  const auto areas = GridBelowLegend(blank, 1, 2);
  const cv::Rect plots[2] = {PlotArea(areas[0]), PlotArea(areas[1])};
  const cv::Rect legend(0, kFigureLegendTop, blank.width(), kFigureLegendHeight);
  auto inside = [&](int x, int y) {
    return plots[0].contains({x, y}) || plots[1].contains({x, y}) || legend.contains({x, y});
  };
  for (std::size_t v = 0; v < 3; ++v) {
    const cv::Scalar c = PaletteColor(v);
    const cv::Vec3b colour(static_cast<uchar>(c[0]), static_cast<uchar>(c[1]), static_cast<uchar>(c[2]));
    int in = 0, out = 0;
    for (int y = 0; y < image.rows; ++y) {
      for (int x = 0; x < image.cols; ++x) {
        if (image.at<cv::Vec3b>(y, x) == colour) (inside(x, y) ? in : out) += 1;
      }
    }
    EXPECT_GT(in, 50) << "colour of vehicle " << v << " inside the plots";
    int in_legend = 0;
    for (int y = legend.y; y < legend.y + legend.height; ++y) {
      for (int x = 0; x < image.cols; ++x) in_legend += image.at<cv::Vec3b>(y, x) == colour ? 1 : 0;
    }
    EXPECT_GT(in_legend, 10) << "vehicle " << v << " in the shared legend";
    EXPECT_EQ(out, 0) << "colour of vehicle " << v << " outside the plots";
  }
}

TEST_F(RenderedFixture, TheVideoHasAFramePerStep) {
  ASSERT_EQ(result_.videos.size(), 1u);
  cv::VideoCapture capture(result_.videos.front().string());
  ASSERT_TRUE(capture.isOpened());
  int frames = 0;
  cv::Mat frame;
  while (capture.read(frame)) {
    EXPECT_EQ(frame.cols, 1280);
    EXPECT_EQ(frame.rows, 720);
    ++frames;
  }
  EXPECT_EQ(frames, 12);
  EXPECT_GE(capture.get(cv::CAP_PROP_FPS), 25.0);
}

// `compare` draws its nine methods into one figure (fig3): each needs a
// colour of its own (the palette had eight, and ploeg-ideal came out in
// predicted's blue).
TEST(Render, ThePaletteHasTwelveDistinctColours) {
  for (std::size_t i = 0; i < 12; ++i) {
    for (std::size_t j = i + 1; j < 12; ++j) EXPECT_NE(PaletteColor(i), PaletteColor(j)) << i << " and " << j;
  }
  EXPECT_EQ(PaletteColor(12), PaletteColor(0)) << "then it repeats";
}

TEST(Render, AMissingColumnIsAClearError) {
  const auto dir = FixtureCopy("render_missing_column");
  // Drop the speed column from steps.csv.
  std::ifstream in(dir / "steps.csv");
  std::string text, line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream stream(line);
    for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
    if (line.back() == ',') cells.emplace_back();
    cells.erase(cells.begin() + 7);  // speed_mps
    for (std::size_t i = 0; i < cells.size(); ++i) text += (i ? "," : "") + cells[i];
    text += "\n";
  }
  in.close();
  std::ofstream(dir / "steps.csv") << text;
  try {
    RenderFolder(dir);
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("steps.csv"), std::string::npos) << message;
    EXPECT_NE(message.find("'speed_mps'"), std::string::npos) << message;
  }
}

TEST(Render, AFolderWithoutARunIsAClearError) {
  const auto dir = testing::FreshDir("render_empty");
  EXPECT_THROW(RenderFolder(dir), InputError);
}

TEST(Render, ARunWithoutPacketsStillRendersWhatApplies) {
  const auto dir = FixtureCopy("render_cacc");
  std::filesystem::remove(dir / "packets.csv");
  std::filesystem::remove(dir / "hops.csv");
  const RenderResult result = RenderFolder(dir);
  EXPECT_TRUE(std::filesystem::exists(dir / "plots" / "fig3.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "plots" / "speed_gap.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "plots" / "schedule.png"));
  EXPECT_EQ(result.videos.size(), 1u);
}

// A platoon of `vehicles` whose followers' peak spacing errors are given.
RunData StringRun(const std::vector<double>& peaks) {
  RunData run;
  run.scenario = "string";
  run.method = "predicted";
  for (std::size_t v = 0; v <= peaks.size(); ++v) {
    VehicleTrace trace;
    trace.id = "v" + std::to_string(v);
    trace.platoon = "p";
    trace.leader = v == 0;
    run.vehicles.push_back(trace);
    const double peak = v == 0 ? std::nan("") : peaks[v - 1];
    const double ahead = v <= 1 ? std::nan("") : peaks[v - 2];
    run.costs.push_back({trace.id, 0.0, peak, peak / ahead});
  }
  return run;
}

// string.png: drawn for a platoon with three followers or more, with each
// run's colour inside the plot areas; nothing for a shorter platoon.
TEST(Render, TheStringPlotShowsEachRunsPeaksByPosition) {
  const auto dir = testing::FreshDir("render_string");
  EXPECT_FALSE(PlotString({StringRun({1.0, 2.0})}));
  RunData headway = StringRun({1.0, 0.8, 0.5, 0.3});
  headway.method = "headway";
  const std::optional<Canvas> figure = PlotString({StringRun({1.0, 2.0, 4.0, 8.0}), headway});
  ASSERT_TRUE(figure);
  const cv::Mat image = Rasterize(*figure);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 1600);
  const auto areas = Grid(NewCanvas(), 1, 2);
  for (std::size_t run = 0; run < 2; ++run) {
    const cv::Scalar c = PaletteColor(run);
    const cv::Vec3b colour(static_cast<uchar>(c[0]), static_cast<uchar>(c[1]), static_cast<uchar>(c[2]));
    for (const cv::Rect& area : areas) {
      const cv::Mat panel = image(PlotArea(area));
      int pixels = 0;
      for (int y = 0; y < panel.rows; ++y) {
        for (int x = 0; x < panel.cols; ++x) pixels += panel.at<cv::Vec3b>(y, x) == colour ? 1 : 0;
      }
      EXPECT_GT(pixels, 50) << "run " << run;
    }
  }
}

// Colour pixels of palette entry `index` inside a panel area's plot area.
int PixelsOf(const cv::Mat& image, const cv::Rect& area, std::size_t index) {
  const cv::Scalar c = PaletteColor(index);
  const cv::Vec3b colour(static_cast<uchar>(c[0]), static_cast<uchar>(c[1]), static_cast<uchar>(c[2]));
  const cv::Mat plot = image(PlotArea(area));
  int pixels = 0;
  for (int y = 0; y < plot.rows; ++y) {
    for (int x = 0; x < plot.cols; ++x) pixels += plot.at<cv::Vec3b>(y, x) == colour ? 1 : 0;
  }
  return pixels;
}

// A campaign without worst-case has no ratios: its figure shows the totals
// (log10 when they span decades) instead of empty panels.
TEST(Render, ACampaignWithoutWorstCaseDrawsItsTotals) {
  const auto dir = testing::FreshDir("render_campaign_totals");
  std::ofstream report(dir / "report.csv");
  report << "variant,h,method,runs,ok,total_median,total_ci_low,total_ci_high,state_total_median,state_total_ci_low,"
            "state_total_ci_high,ratio_to_worst_case_median,ratio_to_worst_case_ci_low,ratio_to_worst_case_ci_high,"
            "state_ratio_to_worst_case_median,state_ratio_to_worst_case_ci_low,state_ratio_to_worst_case_ci_high,"
            "gap_closed_median,gap_closed_ci_low,gap_closed_ci_high,collisions,fallbacks\n";
  const char* rows[] = {"v00,0,predicted,1,1,1.5e7,1.5e7,1.5e7,1.4e7,1.4e7,1.4e7,,,,,,,,,,30,4881",
                        "v01,0.5,predicted,1,1,1.7e5,1.7e5,1.7e5,1.6e5,1.6e5,1.6e5,,,,,,,,,,0,389",
                        "v02,1,predicted,1,1,658,658,658,577,577,577,,,,,,,,,,0,0"};
  for (const char* row : rows) report << row << "\n";
  report.close();
  std::ofstream runs(dir / "runs.csv");
  runs << "run_id,variant,seed,method,h,status,total_cost\n"
       << "v00-s0001-predicted,v00,1,predicted,0,ok,1.5e7\nv01-s0001-predicted,v01,1,predicted,0.5,ok,1.7e5\n"
       << "v02-s0001-predicted,v02,1,predicted,1,ok,658\n";
  runs.close();
  const auto files = DrawCampaignPlots(dir, FigureFormats{true, false, true});
  ASSERT_EQ(files.size(), 4u) << "two figures, each as PNG and PDF";
  EXPECT_TRUE(std::filesystem::exists(dir / "plots" / "boxes.pdf"));
  EXPECT_FALSE(std::filesystem::exists(dir / "plots" / "boxes.svg")) << "not asked for";
  const cv::Mat image = cv::imread((dir / "plots" / "ratio_vs_h.png").string());
  ASSERT_FALSE(image.empty());
  const auto areas = Grid(NewCanvas(), 2, 1);
  EXPECT_GT(PixelsOf(image, areas[0], 0), 50) << "the full measure's totals";
  EXPECT_GT(PixelsOf(image, areas[1], 0), 50) << "the state-only totals";
}

}  // namespace
}  // namespace tandem::render
