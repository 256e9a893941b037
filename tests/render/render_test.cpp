// Rendering a committed fixture run folder (tests/data/render_run, 12 steps
// of a three-vehicle platoon under the predicted method).
#include "render/render.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <unistd.h>

#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "render/chart.h"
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

// Every series colour appears inside the plot areas, and no series colour
// appears outside them (the legend sits inside too).
TEST_F(RenderedFixture, SeriesStayInsideTheirPlotAreas) {
  const cv::Mat image = cv::imread((dir_ / "plots" / "speed_gap.png").string());
  ASSERT_FALSE(image.empty());
  const cv::Mat blank = NewCanvas();
  const auto areas = Grid(blank, 1, 2);
  const cv::Rect plots[2] = {PlotArea(areas[0]), PlotArea(areas[1])};
  auto inside = [&](int x, int y) { return plots[0].contains({x, y}) || plots[1].contains({x, y}); };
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

}  // namespace
}  // namespace tandem::render
