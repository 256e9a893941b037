// Closed-loop DMPC runs on the exact vehicle model (the plant in these tests
// is the model, not SUMO), with the scenario's R-PNC network.
#include "sim/platoon/dmpc_platoon.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "core/vehicle_model.h"
#include "scenario/scenario_loader.h"
#include "sim/compare.h"
#include "sim/cosim_loop.h"
#include "sim/model_plant.h"
#include "sim/net/make_network.h"
#include "sim/net/network_setup.h"
#include "sim/net/rpnc_cell.h"
#include "sim/parts/platoon_members.h"
#include "sim/record/recorder.h"

namespace tandem::sim {
namespace {

Scenario Paper() { return LoadScenario(std::filesystem::path(TANDEM_SOURCE_DIR) / "scenarios/paper.yaml"); }

// Hands every step's DMPC decisions to `check`, then passes them on.
template <typename Check>
class Checked : public Controllers {
 public:
  Checked(Controllers& inner, Check& check) : inner_(inner), check_(check) {}
  std::vector<VehicleCommand> Decide(int k, const std::vector<VehicleObservation>& observed,
                                     Network& network) override {
    std::vector<VehicleCommand> commands = inner_.Decide(k, observed, network);
    std::vector<DmpcTrace> traces;
    for (const VehicleCommand& c : commands) traces.push_back(*c.dmpc);
    check_(k, traces);
    return commands;
  }
  std::vector<Message> Sent() const override { return inner_.Sent(); }
  void Receive(const std::vector<Arrival>& arrivals) override { inner_.Receive(arrivals); }

 private:
  Controllers& inner_;
  Check& check_;
};

// Runs a method through the co-simulation loop on the exact vehicle model
// and hands every step's decisions to `check`.
template <typename Check>
void ClosedLoop(const Scenario& scenario, control::Method method, Check check) {
  const std::vector<Member> members = PlatoonMembers(scenario);
  const std::unique_ptr<Network> network = MakeNetwork(control::SpecOf(method), scenario, members);
  DmpcPlatoon platoon(scenario, members, method, control::QpBackend::kClp);
  Checked<Check> checked(platoon, check);
  ModelPlant plant(scenario, members);
  const auto out = std::filesystem::temp_directory_path() /
                   ("tandem_closed_loop_" + std::to_string(::getpid()) + "_" + control::MethodName(method));
  std::filesystem::create_directories(out);
  Recorder recorder(scenario, members, out, control::MethodName(method), plant.kind(), SpacingOf(scenario, method));
  RunLoop({plant, checked, *network, recorder}, scenario.steps, "", false);
}

// The receiver plans with what its packets carried, not with what the
// sender holds: two identical platoons over one network, one receiving the
// true packets and one receiving the same packets with a changed payload.
// Their senders decide identically; only the followers that got the changed
// payload decide differently, and only once it has arrived.
TEST(DmpcPlatoon, AFollowerUsesWhatItsPacketsCarried) {
  const Scenario scenario = Paper();
  const std::vector<Member> members = PlatoonMembers(scenario);
  RpncCell network(scenario, BuildNetworkSetup(scenario), members);
  DmpcPlatoon truthful(scenario, members, control::Method::kPredicted, control::QpBackend::kClp);
  DmpcPlatoon misled(scenario, members, control::Method::kPredicted, control::QpBackend::kClp);
  std::vector<VehicleObservation> observed;
  for (const Member& m : members) {
    observed.push_back({m.spec->initial_position_m,
                        m.spec->initial_speed_mps,
                        0.0,
                        m.spec->initial_position_m,
                        0.0,
                        90.0,
                        "model",
                        m.spec->initial_position_m,
                        {}});
  }
  std::optional<int> first_arrival;
  int differing = 0;
  for (int k = 0; k < 12; ++k) {
    network.Plan(k, observed);
    const auto a = truthful.Decide(k, observed, network);
    const auto b = misled.Decide(k, observed, network);
    EXPECT_EQ(a[0].input_mps2, b[0].input_mps2) << "the leaders decide alike, k " << k;
    EXPECT_EQ(a[1].dmpc->info_age_used, b[1].dmpc->info_age_used);
    if (!first_arrival) {
      EXPECT_EQ(a[1].dmpc->decision.plan, b[1].dmpc->decision.plan) << "nothing changed has arrived yet, k " << k;
    } else if (a[1].dmpc->decision.plan != b[1].dmpc->decision.plan) {
      ++differing;
    }
    const std::vector<Arrival> deliveries = network.Send(k, truthful.Sent());
    std::vector<Arrival> changed = deliveries;
    for (Arrival& d : changed) {
      if (d.receiver != 1) continue;
      d.message.speed_mps += 1.0;
      if (!first_arrival) first_arrival = k + 1;
    }
    truthful.Receive(deliveries);
    misled.Receive(changed);
  }
  ASSERT_TRUE(first_arrival.has_value());
  EXPECT_GT(differing, 0);
}

// Each new box lies inside the previous one for the same step (docs/method.md
// 2.2), for every vehicle that a follower listens to, across the whole run.
TEST(DmpcPlatoon, PromisesStayNestedInClosedLoop) {
  for (control::Method method : {control::Method::kPredicted, control::Method::kWorstCase}) {
    std::vector<std::vector<double>> previous_plan(3), previous_box(3);
    int checked = 0;
    ClosedLoop(Paper(), method, [&](int k, const std::vector<DmpcTrace>& controls) {
      for (std::size_t v = 0; v + 1 < controls.size(); ++v) {  // the last vehicle is not bound
        const auto& d = controls[v].decision;
        if (k > 0) {
          for (std::size_t m = 0; m + 1 < d.plan.size(); ++m) {
            const double lo = previous_plan[v][m + 1] - previous_box[v][m + 1];
            const double hi = previous_plan[v][m + 1] + previous_box[v][m + 1];
            ASSERT_GE(d.plan[m] - d.box[m], lo - 1e-7) << control::MethodName(method) << " vehicle " << v << " k " << k;
            ASSERT_LE(d.plan[m] + d.box[m], hi + 1e-7) << control::MethodName(method) << " vehicle " << v << " k " << k;
            ++checked;
          }
          // What it applies now lies in what it promised a step ago.
          ASSERT_GE(d.input_mps2, previous_plan[v][1] - previous_box[v][1] - 1e-7);
          ASSERT_LE(d.input_mps2, previous_plan[v][1] + previous_box[v][1] + 1e-7);
        }
        previous_plan[v] = d.plan;
        previous_box[v] = d.box;
      }
    });
    EXPECT_GT(checked, 400);
  }
}

TEST(DmpcPlatoon, WorstCaseIsASingleStage) {
  int decisions = 0;
  ClosedLoop(Paper(), control::Method::kWorstCase, [&](int, const std::vector<DmpcTrace>& controls) {
    for (const auto& c : controls) {
      EXPECT_EQ(c.decision.stage2, control::StageStatus::kSkipped);
      EXPECT_EQ(c.decision.stage2_ms, 0.0);
      ++decisions;
    }
  });
  EXPECT_EQ(decisions, 180);
}

TEST(DmpcPlatoon, PredictedUsesTheAgesTheNetworkDelivers) {
  // The paper's point: at k = 14 the second vehicle holds what the leader
  // sent at k = 10 (forced delays for 10..13).
  ClosedLoop(Paper(), control::Method::kPredicted, [&](int k, const std::vector<DmpcTrace>& controls) {
    if (k == 14) {
      EXPECT_EQ(controls[1].info_age_used, 4);
    }
    if (k > 0) {
      EXPECT_EQ(controls[2].info_age_used, 1) << "pinned to one step";
    }
  });
}

// The paper's table, in shape (docs/method.md 2.7). If an honest implementation
// does not give this shape, the issue is told, not this test weakened.
TEST(PaperScenario, ModelPlantReproducesTheShapeOfThePapersTable) {
  CompareOptions options;
  options.out_dir = std::filesystem::temp_directory_path() / ("tandem_test_paper_shape_" + std::to_string(::getpid()));
  std::filesystem::remove_all(options.out_dir);
  options.show_progress = false;
  options.plant = PlantKind::kModel;
  const auto results = RunComparison(Paper(), options);
  ASSERT_EQ(results.size(), control::AllMethods().size());
  const RunSummary& predicted = results[0];
  const RunSummary& worst = results[1];
  const RunSummary& zero = results[2];
  ASSERT_EQ(predicted.method, "predicted");
  ASSERT_EQ(worst.method, "worst-case");
  ASSERT_EQ(zero.method, "zero-delay");
  EXPECT_LE(predicted.total_cost(), 0.7 * worst.total_cost());
  EXPECT_GE(predicted.vehicles[0].cost, worst.vehicles[0].cost) << "the leader does no better under predicted";
  EXPECT_LE(zero.total_cost(), predicted.total_cost());
  for (const auto* r : {&predicted, &worst, &zero}) {
    EXPECT_EQ(r->collisions.size(), 0u) << r->method;
    EXPECT_EQ(r->bound_violations, 0) << r->method;
  }
}

}  // namespace
}  // namespace tandem::sim

namespace tandem::sim {
namespace {

// A zero-delay bound that is a bound (docs/method.md 2.6): with nothing
// delayed it nests no promises, and on the weight grid of docs/method.md
// 2.7 no DMPC method does better. The model plant, for speed.
TEST(ZeroDelay, IsALowerBoundOfTheDmpcMethodsOnTheWeightGrid) {
  CompareOptions options;
  options.out_dir = std::filesystem::temp_directory_path() / ("tandem_test_zero_bound_" + std::to_string(::getpid()));
  std::filesystem::remove_all(options.out_dir);
  options.show_progress = false;
  options.plant = PlantKind::kModel;
  options.methods = {control::Method::kPredicted, control::Method::kWorstCase, control::Method::kLatest,
                     control::Method::kZeroDelay};
  for (const SweepCell& cell : RunWeightSweep(Paper(), options)) {
    const double zero = cell.results[3].total_cost();
    for (std::size_t m = 0; m < 3; ++m) {
      EXPECT_LE(zero, cell.results[m].total_cost() + 1e-9)
          << cell.results[m].method << " at r " << cell.input_weight << ", q_v " << cell.speed_weight;
    }
  }
}

}  // namespace
}  // namespace tandem::sim
