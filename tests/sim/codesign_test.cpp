// codesign, Tandem's extension of the paper's method (docs/method.md 2.6a),
// in closed loop on the exact vehicle model (the plant in these tests is the
// model, not SUMO), with the scenario's R-PNC network publishing path
// deadlines and likely delays.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>

#include "control/qp/qp_solver.h"
#include "control/robust_check.h"
#include "scenario/scenario_loader.h"
#include "sim/cosim_loop.h"
#include "sim/model_plant.h"
#include "sim/net/make_network.h"
#include "sim/parts/platoon_members.h"
#include "sim/platoon/dmpc_platoon.h"
#include "sim/record/recorder.h"
#include "sim/run.h"

namespace tandem::sim {
namespace {

// paper.yaml over one Gilbert-Elliott cell of scenarios/campaigns/codesign.yaml.
Scenario PaperOnCell(double success_good, double success_bad, double good_to_bad, double bad_to_good) {
  Scenario scenario = LoadScenario(std::filesystem::path(TANDEM_SOURCE_DIR) / "scenarios/paper.yaml");
  ChannelConfig& channel = scenario.network.channel;
  channel.p_success_good = success_good;
  channel.p_success_bad = success_bad;
  channel.p_good_to_bad = good_to_bad;
  channel.p_bad_to_good = bad_to_good;
  return scenario;
}

// The third cell, where delays vary: likely and reliable delays differ there.
Scenario VariableCell(CodesignConfig::Commitment commitment = CodesignConfig{}.commitment) {
  Scenario scenario = PaperOnCell(0.97, 0.5, 0.04, 0.3);
  scenario.control.codesign.commitment = commitment;
  return scenario;
}

// Every step's decisions and sent messages of one closed-loop run.
struct Record {
  std::vector<std::vector<DmpcTrace>> traces;  // [k][vehicle]
  std::vector<std::vector<Message>> sent;      // [k][vehicle]
};

class Recording : public Controllers {
 public:
  Recording(Controllers& inner, Record& record) : inner_(inner), record_(record) {}
  std::vector<VehicleCommand> Decide(int k, const std::vector<VehicleObservation>& observed,
                                     Network& network) override {
    std::vector<VehicleCommand> commands = inner_.Decide(k, observed, network);
    record_.traces.emplace_back();
    for (const VehicleCommand& c : commands) record_.traces.back().push_back(*c.dmpc);
    return commands;
  }
  std::vector<Message> Sent() const override {
    std::vector<Message> sent = inner_.Sent();
    record_.sent.push_back(sent);
    return sent;
  }
  void Receive(const std::vector<Arrival>& arrivals) override { inner_.Receive(arrivals); }

 private:
  Controllers& inner_;
  Record& record_;
};

Record RunClosedLoop(const Scenario& scenario, control::Method method, std::uint64_t seed) {
  Scenario seeded = scenario;
  seeded.seed = seed;
  const std::vector<Member> members = PlatoonMembers(seeded);
  const std::unique_ptr<Network> network = MakeNetwork(control::SpecOf(method), seeded, members);
  DmpcPlatoon platoon(seeded, members, method, control::QpBackend::kDense);
  Record record;
  Recording recording(platoon, record);
  ModelPlant plant(seeded, members);
  const auto out = std::filesystem::temp_directory_path() /
                   ("tandem_codesign_" + std::to_string(::getpid()) + "_" + control::MethodName(method));
  std::filesystem::create_directories(out);
  Recorder recorder(seeded, members, out, control::MethodName(method), plant.kind(), SpacingOf(seeded, method));
  RunLoop({plant, recording, *network, recorder}, seeded.steps, "", false);
  std::filesystem::remove_all(out);
  return record;
}

// A follower plans with the newest message it holds, never an older one: an
// older message's promise is released once a newer one has arrived. And the
// promise it relies on holds: the predecessor's applied inputs lie in the
// boxes of that message, at every step it covers, but where the
// predecessor's own safety brake broke it (docs/method.md 2.6b). Under the
// likely commitment and under codesign's default (none).
TEST(Codesign, AFollowerReliesOnlyOnTheNewestMessageAndThatPromiseHolds) {
  for (const auto commitment : {CodesignConfig::Commitment::kLikely, CodesignConfig{}.commitment}) {
    int relied = 0, committed_short = 0, braked = 0;
    for (std::uint64_t seed : {1, 2, 3}) {
      const Record record = RunClosedLoop(VariableCell(commitment), control::Method::kCodesign, seed);
      const int steps = static_cast<int>(record.traces.size());
      for (int k = 0; k < steps; ++k) {
        const auto& now = record.traces[static_cast<std::size_t>(k)];
        committed_short += now[0].tau_out_steps < 4 && now[0].tau_out_steps > 0 ? 1 : 0;
        for (std::size_t v = 1; v < now.size(); ++v) {
          const DmpcTrace& trace = now[v];
          ASSERT_EQ(trace.info_age_used, trace.newest_age) << "seed " << seed << " k " << k << " vehicle " << v;
          const int s = k - trace.info_age_used;
          if (s < 0) continue;  // the common initial knowledge: no inputs promised
          const Message& used = record.sent[static_cast<std::size_t>(s)][v - 1];
          for (std::size_t l = 0; l < used.plan.size() && s + static_cast<int>(l) < steps; ++l) {
            const DmpcTrace& sender = record.traces[static_cast<std::size_t>(s) + l][v - 1];
            if (sender.safety_braked) {
              ++braked;
              continue;
            }
            ASSERT_LE(std::abs(sender.decision.input_mps2 - used.plan[l]), used.box[l] + 1e-7)
                << "seed " << seed << " k " << k << " vehicle " << v << " relies on step " << s << " + " << l;
            ++relied;
          }
        }
      }
    }
    EXPECT_GT(relied, 1500);
    EXPECT_LT(braked, relied / 20) << "the brake breaks a promise rarely";
    if (commitment == CodesignConfig::Commitment::kLikely) {
      EXPECT_GT(committed_short, 30) << "the leader commits for its likely delay, below the reliable 4, on many steps";
    }
  }
}

// The robust rows hold at every vertex of the boxes codesign's leader
// actually published (under the likely commitment zero for its likely
// delay, b_lead after; under the default none, b_lead from the next step),
// for its follower planning with them at their likely arrival and the ages
// a path deadline gives.
// Returns how many of the checked messages fixed the leader's next two inputs.
int ExpectTheRobustRowsHoldAtTheVertices(CodesignConfig::Commitment commitment) {
  const Scenario scenario = VariableCell(commitment);
  const Record record = RunClosedLoop(scenario, control::Method::kCodesign, 1);
  control::DmpcParams params = DmpcParamsOf(scenario);
  params.hold_beyond_horizon = true;  // as codesign's followers plan (docs/method.md 2.6a)
  const auto solver = control::MakeQpSolver(control::QpBackend::kClp);
  int checked = 0, with_zero_boxes = 0;
  for (std::size_t s = 5; s + 2 < record.sent.size(); ++s) {
    const Message& leader = record.sent[s][0];
    control::FollowerInputs in;
    in.k = static_cast<int>(s) + 2;
    const Message& follower_now = record.sent[s + 2][1];
    in.position_m = follower_now.position_m;
    in.speed_mps = follower_now.speed_mps;
    in.predecessor = leader;
    in.ages = {2, 3, 3, 3, 3};
    in.has_follower = true;
    in.tau_out_steps = 1;
    const control::DmpcDecision d = control::SolveFollower(params, in, *solver);
    if (d.stage1 != control::StageStatus::kSolved) continue;
    EXPECT_LE(control::WorstExcessAtTheVertices(params, in, d), 1e-6) << "message of step " << s;
    ++checked;
    with_zero_boxes += leader.box.size() > 2 && leader.box[1] == 0.0 && leader.box[2] == 0.0 ? 1 : 0;
  }
  EXPECT_GT(checked, 40);
  return with_zero_boxes;
}

TEST(Codesign, TheRobustRowsHoldAtTheVerticesOfTheBoxesItPublishes) {
  const int committed = ExpectTheRobustRowsHoldAtTheVertices(CodesignConfig::Commitment::kLikely);
  const int uncommitted = ExpectTheRobustRowsHoldAtTheVertices(CodesignConfig::Commitment::kNone);
  EXPECT_GT(committed, 20);
  EXPECT_LT(5 * uncommitted, committed) << "without a commitment the leader fixes its inputs ahead rarely";
}

// codesign's followers measure their predecessor on board by default
// (docs/method.md 2.6a): the run is the one with the scenario-wide radar
// reading of 2.3a, to the bit, and differs from the one that estimates it
// from the message.
TEST(Codesign, MeasuresThePredecessorAsTheScenarioWideRadarReadingDoes) {
  const Scenario scenario = VariableCell();
  ASSERT_TRUE(scenario.control.codesign.measure_predecessor);
  Scenario by_key = scenario;
  by_key.control.codesign.measure_predecessor = false;
  by_key.control.predecessor_state = PredecessorState::kMeasured;
  Scenario estimated = by_key;
  estimated.control.predecessor_state = PredecessorState::kMessage;
  const Record measured = RunClosedLoop(scenario, control::Method::kCodesign, 1);
  const Record measured_by_key = RunClosedLoop(by_key, control::Method::kCodesign, 1);
  const Record from_message = RunClosedLoop(estimated, control::Method::kCodesign, 1);
  int differ = 0;
  for (std::size_t k = 0; k < measured.traces.size(); ++k) {
    for (std::size_t v = 0; v < measured.traces[k].size(); ++v) {
      const double input = measured.traces[k][v].decision.input_mps2;
      ASSERT_EQ(input, measured_by_key.traces[k][v].decision.input_mps2) << "k " << k << " vehicle " << v;
      differ += input != from_message.traces[k][v].decision.input_mps2 ? 1 : 0;
    }
  }
  EXPECT_GT(differ, 20) << "the radar changes the followers' inputs";
}

// The held plan lasts one more horizon (docs/method.md 2.6a): on the worst
// cell of codesign.yaml, seed 18, the first follower goes 20 steps without a
// packet while its leader stops accelerating; held without end it kept the
// old acceleration and hit the leader. Here the gap stays open.
TEST(Codesign, AFollowerInALongOutageStopsHoldingItsLeadersOldPlan) {
  const Scenario scenario = PaperOnCell(0.90, 0.20, 0.10, 0.15);  // the worst cell
  const Record record = RunClosedLoop(scenario, control::Method::kCodesign, 18);
  const double length_m = PlatoonMembers(scenario)[0].spec->length_m;
  const int horizon = scenario.control.horizon_steps;
  int oldest_age = 0;
  double smallest_gap_m = 1e9;
  for (std::size_t k = 0; k < record.sent.size(); ++k) {
    oldest_age = std::max(oldest_age, record.traces[k][1].info_age_used);
    smallest_gap_m = std::min(smallest_gap_m, record.sent[k][0].position_m - length_m - record.sent[k][1].position_m);
  }
  EXPECT_GT(oldest_age, 2 * horizon) << "an outage longer than the held plan: the case this test is for";
  EXPECT_GT(smallest_gap_m, 2.0);
}

}  // namespace
}  // namespace tandem::sim
