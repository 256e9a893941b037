#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "control/method.h"
#include "scenario/scenario_loader.h"
#include "sim/run.h"
#include "test_support.h"

// corridor_small.yaml on SUMO under every DMPC method (docs/method.md 1.7):
// what a corridor promises, checked from its output files alone.
namespace tandem::sim {
namespace {

struct HandoverRow {
  int step{};
  std::string from;
  std::string to;
};

class CorridorRun : public ::testing::TestWithParam<control::Method> {};

// Vehicles hand over; no radio hop attempts on a link to a cell its vehicle
// is not attached to at that step, nor while a handover has its radio
// down; no group is ever over capacity; the promises keep phi; no collision
// but under worst-case.
TEST_P(CorridorRun, KeepsItsCellsAndItsPromises) {
  const Scenario scenario = LoadScenario(testing::SourceDir() / "scenarios" / "corridor_small.yaml");
  RunOptions options;
  options.out_dir = testing::FreshDir("corridor_" + control::MethodName(GetParam()));
  options.method = GetParam();
  options.show_progress = false;
  const RunSummary summary = RunScenario(scenario, options);
  EXPECT_TRUE(summary.completed);
  // Worst-case collides at the tails of the platoons whose leaders change
  // speed (7 contacts, in p0-p2 and p5; 1673 fallbacks): its followers must
  // be robust to large boxes with old information, and fall back, as on
  // hard_braking.yaml (docs/results.md).
  if (GetParam() != control::Method::kWorstCase) {
    EXPECT_TRUE(summary.collisions.empty()) << summary.collisions.size() << " collisions";
  }
  RecordProperty("collisions", static_cast<int>(summary.collisions.size()));

  const auto json = nlohmann::json::parse(testing::ReadFile(options.out_dir / "summary.json"));
  const auto& cells = json.at("network_cells");
  EXPECT_EQ(cells.at("cells"), 3);
  EXPECT_EQ(json.at("network_schedule").at("capacity_violations"), 0);

  // Each vehicle's first attachment (from empty), then its handovers.
  std::map<std::string, std::vector<HandoverRow>> attachments;
  std::size_t handover_count = 0;
  for (const auto& row : testing::ReadCsv(options.out_dir / "handovers.csv")) {
    attachments[row.at("vehicle")].push_back({std::stoi(row.at("step")), row.at("from"), row.at("to")});
    handover_count += row.at("from").empty() ? 0 : 1;
  }
  const std::vector<std::string> ids = VehicleIds(scenario);
  const std::set<std::string> vehicles(ids.begin(), ids.end());
  EXPECT_EQ(attachments.size(), vehicles.size()) << "every vehicle attaches";
  EXPECT_EQ(cells.at("handovers").get<std::size_t>(), handover_count);
  EXPECT_GE(handover_count, 50u) << "most vehicles cross a cell border";

  const int interruption = scenario.network.cells->interruption_steps;
  // The cell serving `vehicle` at `step`, and whether a handover had its
  // radio down then.
  auto serving = [&](const std::string& vehicle, int step) -> std::pair<std::string, bool> {
    std::pair<std::string, bool> at{"", false};
    for (const HandoverRow& h : attachments.at(vehicle)) {
      if (h.step <= step) at = {h.to, !h.from.empty() && step < h.step + interruption};
    }
    return at;
  };
  int radio_attempts = 0;
  for (const auto& hop : testing::ReadCsv(options.out_dir / "hops.csv")) {
    const std::string& link = hop.at("link");
    const std::string from = link.substr(0, link.find("->"));
    const std::string to = link.substr(link.find("->") + 2);
    const bool up = vehicles.count(from) == 1;
    if (!up && vehicles.count(to) == 0) continue;  // the backhaul
    const std::string& vehicle = up ? from : to;
    const std::string& station = up ? to : from;
    const int start = std::stoi(hop.at("start_step"));
    for (int step = start; step < start + std::stoi(hop.at("attempts")); ++step) {
      ++radio_attempts;
      const auto [cell, down] = serving(vehicle, step);
      EXPECT_EQ(station, cell) << link << " attempted at step " << step;
      EXPECT_FALSE(down) << link << " attempted at step " << step << " with the radio down";
    }
  }
  EXPECT_GT(radio_attempts, 10000);

  const auto& packets = json.at("network_packets");
  const double phi = packets.at("phi");
  const double promised = packets.at("promised");
  EXPECT_GE(packets.at("on_time_fraction").get<double>(), phi - 3.0 * std::sqrt(phi * (1.0 - phi) / promised));
}

std::vector<control::Method> DmpcMethods() {
  std::vector<control::Method> methods;
  for (control::Method m : control::AllMethods()) {
    if (control::IsDmpc(m)) methods.push_back(m);
  }
  return methods;
}

INSTANTIATE_TEST_SUITE_P(Methods, CorridorRun, ::testing::ValuesIn(DmpcMethods()),
                         [](const ::testing::TestParamInfo<control::Method>& param_info) {
                           std::string name = control::MethodName(param_info.param);
                           std::erase(name, '-');
                           return name;
                         });

}  // namespace
}  // namespace tandem::sim
