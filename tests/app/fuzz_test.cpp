// A seeded fuzz test of the scenario reader and the run (docs/reliability.md):
// every shipped scenario, mutated a few hundred times (deleted keys, wrong
// types, extremes, NaN and infinity, duplicates, syntax errors, huge
// values). A mutant must load or be an input error, nothing else; the
// executable's validate exits 0 or 2 and never dies by a signal; a mutant
// that validates runs 3 steps without exit 1.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/rng.h"
#include "scenario/scenario_loader.h"
#include "test_support.h"

namespace tandem {
namespace {

const std::string kTandem = TANDEM_EXECUTABLE;
constexpr int kMutantsPerScenario = 200;
constexpr int kExecutableChecksPerScenario = 12;  // validate, and run if valid, through the executable

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::size_t Pick(Rng& rng, std::size_t n) { return static_cast<std::size_t>(rng.Uniform() * static_cast<double>(n)); }

// One mutation of a scenario's lines.
std::string Mutate(std::vector<std::string> lines, Rng& rng) {
  static const std::vector<std::string> kValues = {
      "-1",          "0", "1e308", "-1e308",     "nan",       ".nan", ".inf",  "-.inf", "abc",     "[]",           "{}",
      "99999999999", "~", "\"\"",  "2147483648", "0.0000001", "true", "[1, 2", "{a: ",  "*anchor", "!!binary AA=="};
  const std::size_t i = Pick(rng, lines.size());
  std::string& line = lines[i];
  switch (Pick(rng, 5)) {
    case 0:  // delete a key
      lines.erase(lines.begin() + static_cast<long>(i));
      break;
    case 1:  // duplicate a line
      lines.insert(lines.begin() + static_cast<long>(i), line);
      break;
    case 2: {  // replace a value
      const std::size_t colon = line.find(": ");
      if (colon != std::string::npos) line = line.substr(0, colon + 2) + kValues[Pick(rng, kValues.size())];
      break;
    }
    case 3:  // break the syntax
      line.insert(Pick(rng, line.size() + 1), std::string(1, "[{:,'\"\t-"[Pick(rng, 8)]));
      break;
    default:  // swap two lines
      std::swap(line, lines[Pick(rng, lines.size())]);
  }
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

class Fuzz : public ::testing::TestWithParam<std::string> {};

TEST_P(Fuzz, MutantsLoadOrFailAsInputErrorsAndValidOnesRun) {
  const std::string name = GetParam();
  const auto dir = testing::FreshDir("fuzz_" + name);
  std::string original = testing::ReadFile(testing::SourceDir() / "scenarios" / name);
  original.replace(original.find("../sumo_networks"), 16, (testing::SourceDir() / "sumo_networks").string());
  const std::vector<std::string> lines = Lines(original);
  Rng rng(2026, static_cast<std::uint64_t>(std::hash<std::string>{}(name) % 1000));
  int valid = 0, invalid = 0, checked = 0;
  for (int m = 0; m < kMutantsPerScenario; ++m) {
    const std::string text = Mutate(lines, rng);
    const auto file = dir / ("mutant_" + std::to_string(m) + ".yaml");
    std::ofstream(file) << text;
    bool loads = false;
    try {
      LoadScenario(file);
      loads = true;
      ++valid;
    } catch (const InputError&) {
      ++invalid;
    } catch (const std::exception& error) {
      ADD_FAILURE() << name << " mutant " << m << ": not an input error: " << error.what() << "\n" << text;
    }
    if (m % (kMutantsPerScenario / kExecutableChecksPerScenario) != 0) continue;
    ++checked;
    const auto validate = testing::RunCommand(kTandem + " validate " + file.string());
    EXPECT_TRUE(validate.exit_code == 0 || validate.exit_code == 2)
        << name << " mutant " << m << ": exit " << validate.exit_code << "\n"
        << validate.output;
    EXPECT_EQ(validate.exit_code == 0, loads) << name << " mutant " << m;
    if (!loads) continue;
    const auto run =
        testing::RunCommand(kTandem + " run " + file.string() + " --max-steps 3 --quiet --no-render --out " +
                            (dir / ("run_" + std::to_string(m))).string());
    EXPECT_TRUE(run.exit_code == 0 || run.exit_code == 2)
        << name << " mutant " << m << ": exit " << run.exit_code << "\n"
        << run.output << "\n"
        << text;
  }
  RecordProperty("valid_mutants", valid);
  RecordProperty("invalid_mutants", invalid);
  EXPECT_GT(invalid, 0);
  EXPECT_GT(valid, 0);
  EXPECT_EQ(checked, kExecutableChecksPerScenario +
                         (kMutantsPerScenario % (kMutantsPerScenario / kExecutableChecksPerScenario) ? 1 : 0));
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Fuzz, ::testing::ValuesIn(testing::ShippedScenarioFiles()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param.substr(0, param_info.param.find('.'));
                         });

}  // namespace
}  // namespace tandem
