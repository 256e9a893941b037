#pragma once

#include <memory>
#include <vector>

#include "control/delay_policy.h"
#include "control/dmpc.h"
#include "control/method.h"
#include "control/qp/qp_solver.h"
#include "scenario/scenario.h"
#include "sim/parts/controllers.h"
#include "sim/parts/platoon_members.h"
#include "sim/platoon/platoon_mail.h"
#include "sim/platoon/traffic_rules.h"
#include "sim/process/thread_pool.h"

namespace tandem::sim {

control::DmpcParams DmpcParamsOf(const Scenario& scenario);

// The DMPC of every platoon member (docs/method.md 2), in platoon order.
// A follower plans with what its mailbox holds, through its method's delay
// policy; a vehicle's last message is its promise to nest the next one in.
// Under zero-delay the predecessor's message of the same step reaches the
// follower over an ideal link, which is what makes it a bound.
class DmpcPlatoon : public Controllers {
 public:
  // Throws InputError when a follower has no flow from its predecessor.
  // `solver` replaces the backend's (a recording or counting solver, for tools and tests).
  DmpcPlatoon(const Scenario& scenario, const std::vector<Member>& members, control::Method method,
              std::unique_ptr<control::QpSolver> solver);
  DmpcPlatoon(const Scenario& scenario, const std::vector<Member>& members, control::Method method,
              control::QpBackend backend);

  std::vector<VehicleCommand> Decide(int k, const std::vector<VehicleObservation>& observed, Network& network) override;
  std::vector<Message> Sent() const override { return mail_.all_sent(); }
  void Receive(const std::vector<Arrival>& arrivals) override { mail_.Receive(arrivals); }

  const control::DmpcParams& params() const { return params_; }
  // The vehicles of a step decide on `threads` threads (1: in turn). Only
  // where that cannot change a result: the solver is thread-safe, and the
  // method is not zero-delay (whose follower waits for its predecessor's
  // decision of the same step, DecidesInTurn). Returns the threads it will use.
  int SetThreads(int threads);

 private:
  DmpcTrace DecideOne(int k, std::size_t i, const std::vector<VehicleObservation>& observed,
                      const std::vector<DelayPrediction>& predictions);
  // The safety brake's input for follower i, where it lowers the planned one (docs/method.md 2.6b).
  std::optional<double> SafetyBrakeOf(int k, std::size_t i, const std::vector<VehicleObservation>& observed,
                                      double planned_mps2) const;
  control::OwnInputs OwnOf(int k, std::size_t i, const VehicleObservation& observed, int tau_out) const;
  DmpcTrace DecideLeader(int k, std::size_t i, const VehicleObservation& observed, int tau_out);
  DmpcTrace DecideFollower(int k, std::size_t i, const std::vector<VehicleObservation>& observed, int tau_out,
                           const std::vector<DelayPrediction>& predictions);

  const Scenario& scenario_;
  const std::vector<Member>& members_;
  const control::MethodSpec& method_;
  control::CodesignCommitment codesign_commitment_;
  control::DmpcParams params_;
  std::unique_ptr<control::QpSolver> solver_;
  std::unique_ptr<ThreadPool> pool_;  // the vehicles of a step decide at once (see Decide)
  PlatoonMail mail_;                  // a member's last message is its promise to nest the next one in
  TrafficRules traffic_;              // leaders' references and followers' radar mode among SUMO's traffic
  std::vector<std::optional<control::DelayPolicy>> policies_;  // followers only
  SafetyBrake safety_brake_{SafetyBrake::kOff};                // the followers' last check before they apply their plan
  bool measures_predecessor_{false};                           // followers rebase their message on the radar (2.3a)
  int longest_look_back_{0};  // the oldest age a policy may ask for: its worst age (tau_bar or a pinned delay)
};

}  // namespace tandem::sim
