#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "control/dmpc.h"
#include "control/qp/qp_solver.h"
#include "network/rpnc.h"
#include "scenario/scenario.h"
#include "sim/reference_signal.h"

namespace tandem::sim {

// The paper's methods (method.md 2.6).
enum class DmpcMethod { kPredicted, kWorstCase, kZeroDelay };
std::string DmpcMethodName(DmpcMethod method);
std::optional<DmpcMethod> ParseDmpcMethod(const std::string& name);
std::vector<DmpcMethod> AllDmpcMethods();

struct PlantState {
  double position_m{};
  double speed_mps{};
};

// One vehicle's control at one step, with what it used.
struct VehicleControl {
  control::DmpcDecision decision;
  int info_age_used{};             // k minus the sending step of the message it used; 0 for a leader
  int predicted_age_head{};        // d_{k+1} it planned with
  int tau_out_steps{};             // predicted delay of its own message
  bool prediction_failed{false};   // it held older information than the method counts on
};

// Runs the DMPC of every platoon member, in platoon order, and keeps the
// messages each vehicle sent. It sees only what the network delivered
// (`held`) and what the network predicted (`network.predictions()`).
class DmpcPlatoon {
 public:
  DmpcPlatoon(const Scenario& scenario, DmpcMethod method, std::vector<network::FlowConfig> flows,
              const std::string& qp_backend = "clp");

  // `held[f]`: the sending step of the newest packet of flow f that its
  // receiver holds at k (nothing before the first). `network`: the R-PNC
  // after its step k, or nullptr (zero-delay needs none).
  std::vector<VehicleControl> Step(int k, const std::vector<PlantState>& states,
                                   const std::vector<std::optional<int>>& held, const network::RpncNetwork* network);

  const control::DmpcParams& params() const { return params_; }

 private:
  struct Member {
    std::string id;
    int predecessor{-1};
    bool has_follower{false};
    double length_m{5.0};
    int flow_in{-1};   // flow predecessor -> this vehicle
    int flow_out{-1};  // flow this vehicle -> its follower
    LeaderReference reference;  // leaders only
    std::optional<int> predicted_age_now;  // d_{k|k-1}: what it counted on for this step
  };
  const control::Message& MessageOf(int vehicle, int sent_step) const;

  const Scenario& scenario_;
  DmpcMethod method_;
  control::DmpcParams params_;
  std::vector<network::FlowConfig> flows_;
  std::unique_ptr<control::QpSolver> solver_;
  std::vector<Member> members_;
  std::vector<std::map<int, control::Message>> sent_;  // per vehicle: sending step -> message
};

}  // namespace tandem::sim
