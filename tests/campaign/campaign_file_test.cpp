// Campaign files: reading, checking, expanding into variants and runs; and
// the report's bootstrap.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "campaign/campaign_file.h"
#include "campaign/report.h"
#include "core/errors.h"

namespace tandem::campaign {
namespace {

const std::string kPaper = std::string(TANDEM_SOURCE_DIR) + "/scenarios/paper.yaml";

class CampaignFile : public ::testing::Test {
 protected:
  std::filesystem::path Write(const std::string& text) {
    path_ = std::filesystem::temp_directory_path() /
            ("tandem_campaign_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()) + ".yaml");
    std::ofstream(path_) << text;
    return path_;
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::string ErrorFor(const std::string& text) {
    try {
      const Campaign campaign = LoadCampaign(Write(text));
      ValidateVariants(campaign, ExpandVariants(campaign));
    } catch (const InputError& error) {
      return error.what();
    }
    ADD_FAILURE() << "expected an InputError";
    return "";
  }
  std::filesystem::path path_;
};

TEST_F(CampaignFile, ExpandsTheGridFirstAxisSlowestAndZipsGroups) {
  const Campaign campaign =
      LoadCampaign(Write("name: c\nscenario: " + kPaper +
                         "\nmethods: [predicted, worst-case]\nseeds: [3, 5]\n"
                         "grid:\n  control.weights.input: [0.1, 1]\n"
                         "  network.channel.p_success_good: [0.99, 0.9, 0.8]\n"
                         "  network.channel.p_success_bad: [0.5, 0.4, 0.3]\n"
                         "zip:\n  - [network.channel.p_success_good, network.channel.p_success_bad]\n"));
  const auto variants = ExpandVariants(campaign);
  ASSERT_EQ(variants.size(), 6u);  // 2 x (3 zipped)
  EXPECT_EQ(variants[0].Label(),
            "control.weights.input=0.1, network.channel.p_success_good=0.99, "
            "network.channel.p_success_bad=0.5");
  EXPECT_EQ(variants[4].Label(),
            "control.weights.input=1, network.channel.p_success_good=0.9, "
            "network.channel.p_success_bad=0.4");
  const auto runs = ExpandRuns(campaign, variants);
  ASSERT_EQ(runs.size(), 24u);
  EXPECT_EQ(runs[0].run_id, "v00-s0003-predicted");
  EXPECT_EQ(runs[3].run_id, "v00-s0005-worst-case");
  EXPECT_EQ(runs[23].run_id, "v05-s0005-worst-case");
  EXPECT_NO_THROW(ValidateVariants(campaign, variants));
}

TEST_F(CampaignFile, SeedsAsARangeAndEveryMethodByDefault) {
  const Campaign campaign = LoadCampaign(Write("name: c\nscenario: " + kPaper + "\nseeds: {first: 10, count: 3}\n"));
  EXPECT_EQ(campaign.seeds, (std::vector<std::uint64_t>{10, 11, 12}));
  EXPECT_GE(campaign.methods.size(), 9u);
  EXPECT_EQ(ExpandVariants(campaign).size(), 1u);
}

TEST_F(CampaignFile, ZipGroupsMustHaveOneLength) {
  const std::string message = ErrorFor("name: c\nscenario: " + kPaper +
                                       "\nseeds: [1]\ngrid:\n  seed: [1, 2]\n"
                                       "  steps: [20, 30, 40]\nzip:\n  - [seed, steps]\n");
  EXPECT_NE(message.find("grid lists of one length in each zip group"), std::string::npos) << message;
}

TEST_F(CampaignFile, RefusesWhatItCannotRun) {
  EXPECT_NE(ErrorFor("name: c\nscenario: nowhere.yaml\nseeds: [1]\n").find(":2: field 'scenario'"), std::string::npos);
  EXPECT_NE(ErrorFor("name: c\nscenario: " + kPaper + "\nseeds: [1, 1]\n").find("'1' twice"), std::string::npos);
  EXPECT_NE(ErrorFor("name: c\nscenario: " + kPaper + "\nseeds: [-1]\n").find("expected whole numbers >= 0"),
            std::string::npos);
  EXPECT_NE(ErrorFor("name: c\nscenario: " + kPaper + "\nseeds: [1]\nrepeat: 3\n").find("(unknown key)"),
            std::string::npos);
  EXPECT_NE(ErrorFor("name: c\nscenario: " + kPaper + "\nseeds: [1]\nzip:\n  - [a, b]\n").find("paths given in 'grid'"),
            std::string::npos);
  // A grid value is checked as the scenario's own field, and blamed on its line.
  const std::string bad =
      ErrorFor("name: c\nscenario: " + kPaper + "\nseeds: [1]\ngrid:\n  control.horizon_steps: [5, 0]\n");
  EXPECT_NE(bad.find(":5 (grid control.horizon_steps: 0): field 'control.horizon_steps' has value '0'"),
            std::string::npos)
      << bad;
  EXPECT_NE(bad.find("(in variant v01: control.horizon_steps=0)"), std::string::npos) << bad;
}

TEST(Bootstrap, IsSeededAndBracketsTheMedian) {
  const std::vector<double> values = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  const Estimate a = Bootstrap(values);
  const Estimate b = Bootstrap(values);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  EXPECT_DOUBLE_EQ(a.median, 6.0);
  EXPECT_LT(a.low, a.median);
  EXPECT_GT(a.high, a.median);
  EXPECT_GE(a.low, 1.0);
  EXPECT_LE(a.high, 11.0);
  const Estimate one = Bootstrap({4.0});
  EXPECT_DOUBLE_EQ(one.low, 4.0);
  EXPECT_DOUBLE_EQ(one.high, 4.0);
  EXPECT_EQ(Bootstrap({}).samples, 0);
}

}  // namespace
}  // namespace tandem::campaign
