// The HTML report in a real browser (Debian's chromium, headless): a run, a
// compare and a campaign page load with every image and the video, no
// console message, and a screenshot that is not blank; a page whose image
// or video is gone says so.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>

#include "test_support.h"

namespace tandem {
namespace {

const std::string kTandem = TANDEM_EXECUTABLE;

std::string Shipped(const std::string& name) { return (testing::SourceDir() / "scenarios" / name).string(); }

std::string Chromium() {
  for (const char* candidate : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (std::filesystem::exists(candidate)) return candidate;
  }
  return "";
}

struct Browsed {
  std::string checked;  // the page's own data-checked verdict
  std::string console;  // console lines chromium logged
  bool screenshot_blank{true};
};

Browsed Browse(const std::filesystem::path& page, const std::filesystem::path& work) {
  const std::string flags =
      " --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir=" + (work / "profile").string() +
      " --virtual-time-budget=10000 ";
  const std::string url = "file://" + std::filesystem::absolute(page).string();
  Browsed seen;
  const auto dom = testing::RunCommand(Chromium() + flags + "--enable-logging=stderr --v=0 --dump-dom " + url);
  const auto at = dom.output.find("data-checked=\"");
  if (at != std::string::npos) {
    const auto from = at + 14;
    seen.checked = dom.output.substr(from, dom.output.find('"', from) - from);
  }
  std::size_t line_start = 0;
  while (line_start < dom.output.size()) {
    const std::size_t end = dom.output.find('\n', line_start);
    const std::string line = dom.output.substr(line_start, end - line_start);
    if (line.find(":CONSOLE") != std::string::npos) seen.console += line + "\n";
    if (end == std::string::npos) break;
    line_start = end + 1;
  }
  const auto shot = work / "shot.png";
  testing::RunCommand(Chromium() + flags + "--window-size=1280,1600 --screenshot=" + shot.string() + " " + url);
  const cv::Mat image = cv::imread(shot.string(), cv::IMREAD_GRAYSCALE);
  if (!image.empty()) {
    cv::Scalar mean, stddev;
    cv::meanStdDev(image, mean, stddev);
    seen.screenshot_blank = stddev[0] < 5.0;
  }
  return seen;
}

// A loaded machine (ctest -j2 beside SUMO runs) can leave the video
// undecoded when the page's own check runs: up to three tries, every
// verdict shown on failure. A missing file fails all three.
void ExpectLoads(const std::filesystem::path& page, const std::filesystem::path& work) {
  std::string verdicts;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const Browsed seen = Browse(page, work);
    if (seen.checked == "ok" && seen.console.empty() && !seen.screenshot_blank) return;
    verdicts += "try " + std::to_string(attempt + 1) + ": checked '" + seen.checked + "', console '" + seen.console +
                "', blank " + (seen.screenshot_blank ? "yes" : "no") + "\n";
  }
  ADD_FAILURE() << page << " did not load whole:\n" << verdicts;
}

// The figure's SVG as chromium draws it, at the PNG's size.
cv::Mat SvgShot(const std::filesystem::path& svg, const std::filesystem::path& work) {
  const auto shot = work / (svg.stem().string() + "_svg.png");
  testing::RunCommand(Chromium() + " --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir=" +
                      (work / "profile").string() + " --window-size=1600,900 --screenshot=" + shot.string() +
                      " file://" + std::filesystem::absolute(svg).string());
  return cv::imread(shot.string());
}

// How alike two figures are: the correlation, -1..1, of their colours on
// an 8-pixel grid (cells average out antialiasing and the two back ends'
// hinting; the white page does not count, since the mean is taken out).
double Likeness(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat small_a, small_b;
  cv::resize(a, small_a, {200, 112}, 0, 0, cv::INTER_AREA);
  cv::resize(b, small_b, {200, 112}, 0, 0, cv::INTER_AREA);
  small_a.convertTo(small_a, CV_64F);
  small_b.convertTo(small_b, CV_64F);
  small_a -= cv::mean(small_a);
  small_b -= cv::mean(small_b);
  return small_a.dot(small_b) / std::sqrt(small_a.dot(small_a) * small_b.dot(small_b));
}

class Browser : public ::testing::Test {
 protected:
  void SetUp() override {
    if (Chromium().empty())
      GTEST_SKIP() << "chromium is not installed (Debian package chromium): make deps installs it";
  }
};

TEST_F(Browser, ARunPageLoadsWholeAndSaysWhenAFigureOrTheVideoIsGone) {
  const auto work = testing::FreshDir("browser_run");
  const auto run = work / "run";
  ASSERT_EQ(
      testing::RunCommand(kTandem + " run " + Shipped("quickstart.yaml") + " --quiet --out " + run.string()).exit_code,
      0);
  ASSERT_TRUE(std::filesystem::is_regular_file(run / "index.html"));
  ExpectLoads(run / "index.html", work);

  std::filesystem::remove(run / "plots" / "fig3.svg");
  EXPECT_EQ(Browse(run / "index.html", work).checked, "missing plots/fig3.svg");
  for (const auto& video : std::filesystem::directory_iterator(run / "video")) std::filesystem::remove(video.path());
  const std::string checked = Browse(run / "index.html", work).checked;
  EXPECT_NE(checked.find("video/"), std::string::npos) << checked;
}

// The PNG (OpenCV) and the SVG (cairo, drawn by chromium) of each figure
// show the same: close to each other, and far from another figure.
TEST_F(Browser, EachFiguresSvgShowsWhatItsPngShows) {
  const auto work = testing::FreshDir("browser_svg");
  const auto run = work / "run";
  ASSERT_EQ(
      testing::RunCommand(kTandem + " run " + Shipped("quickstart.yaml") + " --quiet --out " + run.string()).exit_code,
      0);
  const auto plots = run / "plots";
  for (const char* name : {"fig3", "speed_gap", "delays", "schedule", "results_table"}) {
    const cv::Mat png = cv::imread((plots / (std::string(name) + ".png")).string());
    const cv::Mat svg = SvgShot(plots / (std::string(name) + ".svg"), work);
    ASSERT_FALSE(png.empty()) << name;
    ASSERT_EQ(svg.size(), png.size()) << name << ": chromium's screenshot of the SVG";
    const double likeness = Likeness(png, svg);
    std::cout << name << ": PNG and SVG alike " << likeness << "\n";
    EXPECT_GT(likeness, 0.9) << name;
  }
  const cv::Mat other = cv::imread((plots / "speed_gap.png").string());
  const double apart = Likeness(other, SvgShot(plots / "fig3.svg", work));
  std::cout << "speed_gap.png and fig3.svg alike " << apart << "\n";
  EXPECT_LT(apart, 0.7) << "the check tells two figures apart";
}

TEST_F(Browser, ACompareAndACampaignPageLoadWhole) {
  const auto work = testing::FreshDir("browser_compare");
  const auto compare = work / "compare";
  ASSERT_EQ(testing::RunCommand(kTandem + " compare " + Shipped("quickstart.yaml") +
                                " --methods predicted,latest --quiet --out " + compare.string())
                .exit_code,
            0);
  ExpectLoads(compare / "index.html", work);
  ExpectLoads(compare / "predicted" / "index.html", work);

  const auto campaign = work / "campaign";
  ASSERT_EQ(testing::RunCommand(kTandem + " campaign " + Shipped("campaigns/quickstart_seeds.yaml") +
                                " --jobs 2 --quiet --out " + campaign.string())
                .exit_code,
            0);
  ExpectLoads(campaign / "index.html", work);
  ExpectLoads(campaign / "pages" / "v00-s0001-predicted.html", work);
}

}  // namespace
}  // namespace tandem
