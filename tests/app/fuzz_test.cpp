// A seeded fuzz test of the scenario reader and the run (docs/reliability.md):
// every shipped scenario, mutated a few hundred times (deleted keys, wrong
// types, extremes, NaN and infinity, duplicates, syntax errors, huge
// values). A mutant must load or be an input error, nothing else; the
// executable's validate exits 0 or 2 and never dies by a signal; a mutant
// that validates runs 3 steps without exit 1.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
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
  // Every path to the networks (a network, a route file) from the mutants' folder.
  const std::string networks = (testing::SourceDir() / "sumo_networks").string();
  for (auto at = original.find("../sumo_networks"); at != std::string::npos; at = original.find("../sumo_networks")) {
    original.replace(at, 16, networks);
  }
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

// Hostile --set values on every number, flag and name of paper.yaml: each
// loads or is an input error; never a non-finite, null or absurd number,
// and no control character reaches a message raw.
TEST(FuzzSet, HostileValuesAreInputErrorsWithPrintableMessages) {
  const std::vector<std::string> fields = {"control.weights.input",
                                           "control.input_bounds.max_mps2",
                                           "control.horizon_steps",
                                           "network.phi",
                                           "network.horizon_steps",
                                           "steps",
                                           "step_length_s",
                                           "control.disturbance_feedback",
                                           "name",
                                           "platoons[0].vehicles[1].length_m"};
  const std::vector<std::string> values = {"inf",        ".inf", "-.inf",       "nan",    ".nan",  "1e308",
                                           "-1e308",     "1e13", "null",        "~",      "",      "500",
                                           "2147483648", "a\nb", "\x1b[31mred", "[1, 2]", "{a: 1}"};
  const auto paper = testing::SourceDir() / "scenarios" / "paper.yaml";
  int refused = 0;
  for (const std::string& field : fields) {
    for (const std::string& value : values) {
      ScenarioLoadOptions options;
      options.overrides.push_back(ParseSetFlag(field + "=" + value));  // as the command line makes it
      try {
        const Scenario scenario = LoadScenario(paper, options);
        EXPECT_TRUE(std::isfinite(scenario.control.weights.input) && std::isfinite(scenario.network.phi))
            << field << "=" << value;
        EXPECT_LE(scenario.control.horizon_steps, 50) << field << "=" << value;
      } catch (const InputError& error) {
        ++refused;
        const std::string message = error.what();
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        EXPECT_EQ(message.find('\x1b'), std::string::npos) << message;
      } catch (const std::exception& error) {
        ADD_FAILURE() << field << "=" << value << ": not an input error: " << error.what();
      }
    }
  }
  EXPECT_GT(refused, static_cast<int>(fields.size()));
  for (const char* value : {"inf", "null", "1e308", "nan"}) {
    const auto result =
        testing::RunCommand(kTandem + " validate " + paper.string() + " --set control.weights.input=" + value);
    EXPECT_EQ(result.exit_code, 2) << value << ": " << result.output;
  }
}

// A YAML alias bomb (a few kilobytes that expand to 10^10 nodes) is refused
// at once, not walked for minutes.
TEST(FuzzSet, AnAliasBombIsRefusedQuickly) {
  const auto dir = testing::FreshDir("fuzz_alias");
  std::ostringstream text;
  text << "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 10; ++i) {
    text << "a" << i << ": &a" << i << " [";
    for (int j = 0; j < 10; ++j) text << (j ? ", " : "") << "*a" << i - 1;
    text << "]\n";
  }
  std::ofstream(dir / "bomb.yaml") << text.str();
  const auto start = std::chrono::steady_clock::now();
  const auto result = testing::RunCommand(kTandem + " validate " + (dir / "bomb.yaml").string());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("YAML nodes"), std::string::npos) << result.output;
  EXPECT_LT(seconds, 30.0) << "the bound holds long before the expansion would end";
}

// A file whose lines end in CR alone says so, not "syntax error" or "empty".
TEST(FuzzSet, CrOnlyLineEndsAreNamed) {
  const auto dir = testing::FreshDir("fuzz_cr");
  std::string text = testing::ReadFile(testing::SourceDir() / "scenarios" / "paper.yaml");
  for (char& c : text) {
    if (c == '\n') c = '\r';
  }
  std::ofstream(dir / "cr.yaml", std::ios::binary) << text;
  const auto result = testing::RunCommand(kTandem + " validate " + (dir / "cr.yaml").string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("end in CR alone"), std::string::npos) << result.output;
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Fuzz, ::testing::ValuesIn(testing::ShippedScenarioFiles()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param.substr(0, param_info.param.find('.'));
                         });

}  // namespace
}  // namespace tandem
