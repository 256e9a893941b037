#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "network/rpnc.h"
#include "network/serving_cells.h"

// A corridor of cells (docs/method.md 1.7): serving cells with an A3-like
// handover, radio links built only in reach, a wired backhaul, and R-PNC
// planning on the topology ahead.
namespace tandem::network {
namespace {

const PathLoss kCurve{true, 1200.0, 100.0};

std::vector<NodePosition> Along(double x0, double step_m, int steps) {
  std::vector<NodePosition> path;
  for (int k = 0; k < steps; ++k) path.push_back({x0 + step_m * k, 0.0});
  return path;
}

TEST(ServingCells, QualityIsTheCurvesFactorInDecibelsAndStaysFiniteFarAway) {
  for (double d : {0.0, 900.0, 1200.0, 1500.0, 2500.0}) {
    EXPECT_NEAR(ReceivedQualityDb(kCurve, d), 10.0 * std::log10(kCurve.Factor(d)), 1e-9) << d;
  }
  const double far = ReceivedQualityDb(kCurve, 1e6);
  EXPECT_TRUE(std::isfinite(far));
  EXPECT_LT(far, -40000.0);
  EXPECT_GT(ReceivedQualityDb(kCurve, 1000.0), ReceivedQualityDb(kCurve, 1001.0));
}

// A vehicle driving from station 0 towards station 1 hands over once, the
// time-to-trigger after the neighbour first beats its cell by the
// hysteresis, and has no radio for the interruption from then on.
TEST(ServingCells, HandsOverAfterTheHysteresisHeldForTheTimeToTrigger) {
  const std::vector<NodePosition> stations{{0.0, 50.0}, {2000.0, 50.0}};
  const HandoverConfig config{2.0, 3, 2};
  ServingCells cells(stations, {{0, 1}}, kCurve, config);
  const std::vector<NodePosition> path = Along(600.0, 20.0, 60);
  int first_better = -1;
  for (int k = 0; k < static_cast<int>(path.size()) && first_better < 0; ++k) {
    const auto q = [&](const NodePosition& s) {
      return ReceivedQualityDb(kCurve, std::hypot(path[k].x_m - s.x_m, 50.0));
    };
    if (q(stations[1]) > q(stations[0]) + config.hysteresis_db) first_better = k;
  }
  ASSERT_GT(first_better, 0);
  std::vector<Handover> handovers;
  for (int k = 0; k < static_cast<int>(path.size()); ++k) {
    for (const Handover& h : cells.Update(k, {path[static_cast<std::size_t>(k)]})) handovers.push_back(h);
    const CellAttachment& a = cells.attachments().front();
    const int expected_step = first_better + config.time_to_trigger_steps - 1;
    EXPECT_EQ(a.serving, k < expected_step ? 0 : 1) << "step " << k;
    EXPECT_EQ(a.interrupted(k), k >= expected_step && k < expected_step + config.interruption_steps) << k;
  }
  ASSERT_EQ(handovers.size(), 1u);
  EXPECT_EQ(handovers[0].step, first_better + config.time_to_trigger_steps - 1);
  EXPECT_EQ(handovers[0].from, 0);
  EXPECT_EQ(handovers[0].to, 1);
  // Under a hysteresis no neighbour overcomes, the vehicle stays.
  ServingCells sticky(stations, {{0, 1}}, kCurve, {50.0, 1, 1});
  for (int k = 0; k < static_cast<int>(path.size()); ++k) EXPECT_TRUE(sticky.Update(k, {path[k]}).empty());
}

// The serving cells that Forecast predicts along the true trajectory are the
// ones Update then chooses, step by step, with the same interruptions.
TEST(ServingCells, ForecastAlongTheTrueTrajectoryIsWhatHappens) {
  const std::vector<NodePosition> stations{{0.0, 50.0}, {2000.0, 50.0}, {4000.0, 50.0}};
  const HandoverConfig config{1.0, 2, 1};
  const std::vector<std::vector<NodePosition>> paths{Along(500.0, 40.0, 120), Along(3500.0, -30.0, 120)};
  ServingCells cells(stations, {{0, 1, 2}, {0, 1, 2}}, kCurve, config);
  constexpr int kHorizon = 8;
  std::map<std::pair<int, int>, int> forecast;  // (vehicle, step) -> cell predicted at step - t, last written wins
  int compared = 0;
  int handovers = 0;
  for (int k = 0; k + kHorizon < 120; ++k) {
    handovers += static_cast<int>(cells.Update(k, {paths[0][k], paths[1][k]}).size());
    for (std::size_t v = 0; v < 2; ++v) {
      const CellAttachment& a = cells.attachments()[v];
      const auto found = forecast.find({static_cast<int>(v), k});
      if (found != forecast.end()) {
        EXPECT_EQ(found->second, a.interrupted(k) ? -1 : a.serving) << "vehicle " << v << " step " << k;
        ++compared;
      }
    }
    std::vector<std::vector<NodePosition>> ahead(kHorizon);
    for (int t = 0; t < kHorizon; ++t) ahead[t] = {paths[0][k + t], paths[1][k + t]};
    const auto predicted = cells.Forecast(k, ahead);
    for (std::size_t v = 0; v < 2; ++v) {
      for (int t = 1; t < kHorizon; ++t) forecast[{static_cast<int>(v), k + t}] = predicted[v][t];
    }
  }
  EXPECT_GE(handovers, 3);
  EXPECT_GT(compared, 200);
}

TEST(Corridor, BuildsRadioLinksOnlyInReachAndWiresNeighbouringStations) {
  const Topology t =
      BuildCorridor({"a", "b"}, {{"s1", 2, 2}, {"s2", 2, 2}, {"s3", 2, 2}}, {{0, 1}, {2}}, {5, 2, false});
  int radio = 0;
  std::set<std::pair<std::string, std::string>> wired;
  for (const Link& link : t.links()) {
    const std::string from = t.nodes()[link.from].id;
    const std::string to = t.nodes()[link.to].id;
    if (link.wired()) {
      wired.insert({from, to});
      EXPECT_EQ(link.latency_steps, 2);
      ASSERT_EQ(link.groups.size(), 1u);
      EXPECT_EQ(t.groups()[link.groups[0]].capacity, 5);
      continue;
    }
    ++radio;
    const std::string vehicle = link.from < 2 ? from : to;
    const std::string station = link.from < 2 ? to : from;
    EXPECT_TRUE((vehicle == "a" && station != "s3") || (vehicle == "b" && station == "s3")) << from << "->" << to;
  }
  EXPECT_EQ(radio, 6);  // a: 2 stations, b: 1, both ways
  const std::set<std::pair<std::string, std::string>> neighbours{
      {"s1", "s2"}, {"s2", "s1"}, {"s2", "s3"}, {"s3", "s2"}};
  EXPECT_EQ(wired, neighbours);
  EXPECT_EQ(BuildCorridor({"a"}, {{"s1", 1, 1}, {"s2", 1, 1}, {"s3", 1, 1}}, {{0}}, {1, 1, true}).links().size(), 8u);
}

// One flow, its sender driving out of its receiver's cell: before the
// handover its packets go up and down through the receiver's cell; after it,
// up to the new cell and over the backhaul. No radio hop ever attempts on a
// link to a cell its vehicle is not attached to, a hop planned before the
// handover never outlasts it, and the promises keep phi.
TEST(Corridor, AFlowWhoseSenderCrossesACellBorderMovesItsScheduleToTheNewCell) {
  constexpr int kSteps = 400;
  constexpr int kHorizon = 10;
  const std::vector<NodePosition> stations{{0.0, 50.0}, {2000.0, 50.0}};
  const Topology topology =
      BuildCorridor({"sender", "receiver"}, {{"s1", 4, 4}, {"s2", 4, 4}}, {{0, 1}, {0, 1}}, {4, 1, false});
  RpncConfig config;
  config.chain = GilbertElliott(0.95, 0.5, 0.05, 0.3);
  config.path_loss = kCurve;
  config.horizon_steps = kHorizon;
  config.flows = {{"sender->receiver", 0, 1, 1, std::nullopt}};
  RpncNetwork network(topology, config, 3);
  ServingCells cells(stations, {{0, 1}, {0, 1}}, kCurve, {1.0, 2, 1});
  auto sender_at = [](int k) { return NodePosition{600.0 + 3.0 * k, 0.0}; };
  const NodePosition receiver{300.0, 0.0};
  std::vector<std::vector<int>> serving;  // [step][vehicle], -1 while interrupted
  int handover_step = -1;
  for (int k = 0; k < kSteps; ++k) {
    for (const Handover& h : cells.Update(k, {sender_at(k), receiver})) handover_step = h.vehicle == 0 ? k : -2;
    std::vector<std::vector<NodePosition>> ahead;
    for (int t = 0; t < kHorizon; ++t) ahead.push_back({sender_at(k + t), receiver});
    const auto predicted = cells.Forecast(k, ahead);
    serving.push_back({predicted[0][0], predicted[1][0]});
    network.Plan(k, {sender_at(k), receiver, stations[0], stations[1]}, AvailabilityAhead(topology, predicted));
    network.Send(k, {});
  }
  ASSERT_GT(handover_step, 20) << "the sender hands over once, well into the run";
  ASSERT_LT(handover_step, kSteps - 50);

  std::map<std::string, int> before, after;  // link id -> hops started
  for (const HopRecord& hop : network.hops()) {
    const Link& link = topology.links()[hop.link];
    (hop.start_step < handover_step ? before : after)[link.id]++;
    if (link.wired()) continue;
    const int vehicle = link.from < 2 ? link.from : link.to;
    const int station = (link.from < 2 ? link.to : link.from) - 2;
    for (int step = hop.start_step; step < hop.start_step + hop.attempts; ++step) {
      EXPECT_EQ(serving[step][vehicle], station) << link.id << " attempted at step " << step;
    }
  }
  EXPECT_GT(before["sender->s1"], 10);
  EXPECT_GT(before["s1->receiver"], 10);
  EXPECT_EQ(before["s1->s2"] + before["s2->s1"], 0) << "no backhaul while both are in one cell";
  EXPECT_GT(after["sender->s2"], 100);
  EXPECT_GT(after["s2->s1"], 100) << "the packets cross the backhaul to the receiver's cell";
  EXPECT_GT(after["s1->receiver"], 100);
  EXPECT_LE(after["sender->s1"], 1) << "at most a best-effort hop taken before the handover was known";
  EXPECT_EQ(network.counters().capacity_violations, 0);

  std::map<int, int> arrival_of;  // sent step -> arrival
  int promised = 0, on_time = 0, across = 0;
  for (const PacketRecord& p : network.packets()) {
    if (p.arrival_step) arrival_of[p.sent_step] = *p.arrival_step;
  }
  for (const PacketRecord& p : network.packets()) {
    if (!p.predicted_arrival_step || *p.predicted_arrival_step >= kSteps - 1) continue;
    ++promised;
    across += p.sent_step <= handover_step && *p.predicted_arrival_step > handover_step ? 1 : 0;
    const auto newer = arrival_of.lower_bound(p.sent_step);
    bool met = false;
    for (auto it = newer; it != arrival_of.end() && !met; ++it) met = it->second <= *p.predicted_arrival_step;
    on_time += met ? 1 : 0;
  }
  std::printf(
      "handover at step %d; hops before: up %d, down %d; after: up %d (old cell %d), backhaul %d, down %d; "
      "on time %d of %d promised, %d across the handover\n",
      handover_step, before["sender->s1"], before["s1->receiver"], after["sender->s2"], after["sender->s1"],
      after["s2->s1"], after["s1->receiver"], on_time, promised, across);
  ASSERT_GT(promised, 300);
  const double phi = config.phi;
  EXPECT_GE(static_cast<double>(on_time) / promised, phi - 3.0 * std::sqrt(phi * (1.0 - phi) / promised))
      << on_time << " of " << promised << " (" << across << " promised across the handover)";
}

}  // namespace
}  // namespace tandem::network
