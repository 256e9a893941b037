#include "sim/run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include "control/path_cacc.h"
#include "core/errors.h"
#include "core/number_format.h"
#include "core/vehicle_model.h"
#include "sim/dmpc_platoon.h"
#include "sim/network_outputs.h"
#include "sim/network_setup.h"
#include "sim/progress.h"
#include "sim/reference_signal.h"
#include "sim/run_outputs.h"
#include "sim/sumo_session.h"

namespace tandem::sim {
namespace {

constexpr const char* kRouteId = "tandem_route";
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// One platoon member, flattened across platoons, with what the loop needs.
struct Member {
  const VehicleSpec* spec{};
  const Platoon* platoon{};
  int predecessor{-1};  // index into the member list; -1 for a leader
  int leader{-1};       // the platoon's leader
  LeaderReference reference;  // leaders only
};

std::vector<Member> Flatten(const Scenario& scenario) {
  std::vector<Member> members;
  for (const Platoon& platoon : scenario.platoons) {
    const int leader = static_cast<int>(members.size());
    for (std::size_t i = 0; i < platoon.vehicles.size(); ++i) {
      Member m;
      m.spec = &platoon.vehicles[i];
      m.platoon = &platoon;
      m.leader = leader;
      m.predecessor = i == 0 ? -1 : static_cast<int>(members.size()) - 1;
      if (i == 0) m.reference = ReferenceOf(scenario, *m.spec);
      members.push_back(std::move(m));
    }
  }
  return members;
}

struct Observed {
  SumoVehicleReading reading;
  double position_m{};  // along the route: initial position plus odometer
};

// The cacc method: the leader applies its reference; each follower applies
// the PATH CACC with its predecessor's and leader's inputs of this step, as
// over an ideal network (zero delay, no loss).
std::vector<double> CaccInputs(const Scenario& scenario, const std::vector<Member>& members,
                               const std::vector<Observed>& observed, int k) {
  const control::PathCaccGains gains{scenario.cacc.c1, scenario.cacc.xi, scenario.cacc.omega_n_radps};
  const InputBounds& bounds = scenario.control.input_bounds;
  std::vector<double> inputs(members.size(), 0.0);
  for (std::size_t i = 0; i < members.size(); ++i) {
    const Member& m = members[i];
    double u = 0.0;
    if (m.predecessor < 0) {
      u = m.reference.inputs[static_cast<std::size_t>(k)];
    } else {
      const auto pred = static_cast<std::size_t>(m.predecessor);
      const auto lead = static_cast<std::size_t>(m.leader);
      control::PathCaccInputs in;
      in.position_m = observed[i].position_m;
      in.speed_mps = observed[i].reading.speed_mps;
      in.predecessor_position_m = observed[pred].position_m;
      in.predecessor_length_m = members[pred].spec->length_m;
      in.predecessor_speed_mps = observed[pred].reading.speed_mps;
      in.predecessor_accel_mps2 = inputs[pred];
      in.leader_speed_mps = observed[lead].reading.speed_mps;
      in.leader_accel_mps2 = inputs[lead];
      u = control::PathCaccAcceleration(gains, in, scenario.control.desired_gap_m);
    }
    inputs[i] = std::clamp(u, bounds.min_mps2, bounds.max_mps2);
  }
  return inputs;
}

void InsertVehicles(SumoSession& session, const Scenario& scenario, const std::vector<Member>& members) {
  // A loop starts two laps long; ExtendLoopRoute keeps it so.
  std::vector<std::string> route = scenario.sumo.route_edges;
  if (scenario.sumo.loop) route.insert(route.end(), scenario.sumo.route_edges.begin(), scenario.sumo.route_edges.end());
  session.AddRoute(kRouteId, route);
  for (const Member& m : members) {
    const std::string type_id = "tandem_" + m.spec->id;
    session.AddVehicleType({type_id, m.spec->length_m});
    session.AddVehicle({m.spec->id, kRouteId, type_id, m.platoon->lane, m.spec->initial_position_m,
                        m.spec->initial_speed_mps});
  }
  session.Step();  // SUMO inserts the vehicles during this step
  for (const Member& m : members) {
    if (!session.HasVehicle(m.spec->id)) {
      throw InputError("SUMO did not insert vehicle '" + m.spec->id + "' at " +
                       FormatDouble(m.spec->initial_position_m) + " m on lane " +
                           std::to_string(m.platoon->lane) + " of edge '" + scenario.sumo.route_edges.front() +
                           "'; check that the position fits on the first edge and the lane exists (see sumo.log)");
    }
  }
}

// Collisions SUMO reports at a step; a pair that stays in contact over
// several steps counts once, at its first step.
void RecordCollisions(const SumoSession& session, int step, std::set<std::pair<std::string, std::string>>& touching,
                      std::vector<CollisionEvent>& events) {
  std::set<std::pair<std::string, std::string>> now;
  for (const SumoCollision& c : session.Collisions()) {
    const auto pair = std::minmax(c.collider, c.victim);
    now.insert({pair.first, pair.second});
    if (touching.count({pair.first, pair.second}) == 0) {
      events.push_back({step, c.collider, c.victim, c.lane_id});
    }
  }
  touching = std::move(now);
}

}  // namespace

std::optional<Method> ParseMethod(const std::string& name) {
  for (Method m : {Method::kPredicted, Method::kWorstCase, Method::kZeroDelay, Method::kCacc}) {
    if (MethodName(m) == name) return m;
  }
  return std::nullopt;
}

std::string MethodName(Method method) {
  switch (method) {
    case Method::kPredicted: return "predicted";
    case Method::kWorstCase: return "worst-case";
    case Method::kZeroDelay: return "zero-delay";
    case Method::kCacc: return "cacc";
  }
  return "unknown";
}

std::vector<std::string> MethodNames() { return {"predicted", "worst-case", "zero-delay", "cacc"}; }

namespace {

std::optional<DmpcMethod> AsDmpcMethod(Method method) {
  switch (method) {
    case Method::kPredicted: return DmpcMethod::kPredicted;
    case Method::kWorstCase: return DmpcMethod::kWorstCase;
    case Method::kZeroDelay: return DmpcMethod::kZeroDelay;
    case Method::kCacc: return std::nullopt;
  }
  return std::nullopt;
}

// The DMPC methods' half of a step (docs/architecture.md, "One co-simulation
// step", 2 to 4): what receivers hold, the network step with SUMO's
// positions, and every controller with exactly what was delivered to it.
class DmpcLoop {
 public:
  DmpcLoop(const Scenario& scenario, DmpcMethod method, const std::string& qp_backend)
      : setup_(BuildNetworkSetup(scenario)),
        network_(setup_.topology, setup_.config, scenario.seed),
        platoon_(scenario, method, setup_.config.flows, qp_backend) {}

  std::vector<VehicleControl> Step(int k, const std::vector<Observed>& observed, double* rpnc_ms) {
    std::vector<std::optional<int>> held;
    for (std::size_t f = 0; f < setup_.config.flows.size(); ++f) {
      held.push_back(network_.NewestDeliveredSentStep(static_cast<int>(f)));
    }
    std::vector<network::NodePosition> positions(setup_.topology.nodes().size());
    std::vector<PlantState> states;
    for (std::size_t v = 0; v < observed.size(); ++v) {
      positions[v] = {observed[v].reading.x_m, observed[v].reading.y_m};
      states.push_back({observed[v].position_m, observed[v].reading.speed_mps});
    }
    for (std::size_t b = 0; b < setup_.base_station_positions.size(); ++b) {
      positions[observed.size() + b] = setup_.base_station_positions[b];
    }
    network_.Step(k, positions);
    *rpnc_ms = network_.step_stats().back().solve_ms;
    return platoon_.Step(k, states, held, &network_);
  }

  const network::RpncNetwork& network() const { return network_; }

 private:
  NetworkSetup setup_;
  network::RpncNetwork network_;
  DmpcPlatoon platoon_;
};

}  // namespace

RunSummary RunScenario(const Scenario& scenario, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(options.out_dir);

  RunSummary summary;
  summary.scenario = scenario.name;
  summary.scenario_file = scenario.source_file;
  summary.method = MethodName(options.method);
  summary.seed = scenario.seed;
  summary.steps_planned = scenario.steps;
  summary.step_length_s = scenario.step_length_s;
  summary.base_stations = scenario.network.base_stations;

  const std::vector<Member> members = Flatten(scenario);
  MetricsAccumulator metrics(scenario.platoons, scenario.control.weights, scenario.step_length_s);
  StepsCsv steps_csv(options.out_dir / "steps.csv");
  TimingCsv timing_csv(options.out_dir / "timing.csv");
  const std::optional<DmpcMethod> dmpc_method = AsDmpcMethod(options.method);
  std::optional<DmpcLoop> dmpc;
  if (dmpc_method) dmpc.emplace(scenario, *dmpc_method, options.qp_backend);
  const auto& box = scenario.control.relative_state_bounds;

  SumoOptions sumo_options;
  sumo_options.network_file = scenario.sumo.network_file;
  sumo_options.step_length_s = scenario.step_length_s;
  sumo_options.fcd_output = options.out_dir / "fcd.xml";
  sumo_options.log_file = options.out_dir / "sumo.log";
  sumo_options.traci_port = options.traci_port;
  sumo_options.traci_host = options.traci_host;
  sumo_options.quiet = !options.show_progress;

  auto finish = [&] {
    summary.vehicles = metrics.Finish();
    if (dmpc) {
      WritePacketsCsv(options.out_dir / "packets.csv", dmpc->network());
      WriteHopsCsv(options.out_dir / "hops.csv", dmpc->network());
      summary.network = NetworkSummary(dmpc->network());
    }
    summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    const double simulated_s = summary.steps_done * scenario.step_length_s;
    summary.real_time_factor = summary.wall_s > 0.0 ? simulated_s / summary.wall_s : kNan;
    WriteSummaryJson(options.out_dir / "summary.json", summary);
  };

  try {
    // The session closes, and SUMO flushes fcd.xml, before the summary is written.
    SumoSession session(sumo_options);
    summary.sumo_backend = session.backend_name();
    summary.sumo_version = session.sumo_version();
    InsertVehicles(session, scenario, members);

    std::set<std::pair<std::string, std::string>> touching;
    std::vector<Observed> observed(members.size());
    ProgressBar progress(scenario.name + " " + summary.method, scenario.steps, options.show_progress);
    for (int k = 0; k < scenario.steps; ++k) {
      const double sumo_time_s = session.state_time_s();
      for (std::size_t i = 0; i < members.size(); ++i) {
        observed[i].reading = session.ReadVehicle(members[i].spec->id);
        observed[i].position_m = members[i].spec->initial_position_m + observed[i].reading.odometer_m;
      }
      RecordCollisions(session, k, touching, summary.collisions);

      std::vector<VehicleControl> controls;
      double rpnc_ms = std::numeric_limits<double>::quiet_NaN();
      std::vector<double> inputs;
      if (dmpc) {
        controls = dmpc->Step(k, observed, &rpnc_ms);
        summary.rpnc_ms.push_back(rpnc_ms);
        for (const VehicleControl& c : controls) inputs.push_back(c.decision.input_mps2);
      } else {
        inputs = CaccInputs(scenario, members, observed, k);
      }
      for (std::size_t i = 0; i < members.size(); ++i) {
        const double applied = session.CommandAcceleration(members[i].spec->id, observed[i].reading.speed_mps, inputs[i]);
        if (applied != inputs[i]) ++summary.speed_clamps;
        inputs[i] = applied;
      }

      for (std::size_t i = 0; i < members.size(); ++i) {
        const Member& m = members[i];
        StepRecord record;
        record.k = k;
        record.time_s = k * scenario.step_length_s;
        record.sumo_time_s = sumo_time_s;
        record.vehicle = m.spec->id;
        record.platoon = m.platoon->id;
        record.method = summary.method;
        record.position_m = observed[i].position_m;
        record.speed_mps = observed[i].reading.speed_mps;
        record.accel_mps2 = inputs[i];
        record.x_m = observed[i].reading.x_m;
        record.y_m = observed[i].reading.y_m;
        record.angle_deg = observed[i].reading.angle_deg;
        record.lane = observed[i].reading.lane_id;
        record.lane_position_m = observed[i].reading.lane_position_m;
        if (dmpc) {
          const VehicleControl& c = controls[i];
          record.stage1_status = control::StageStatusName(c.decision.stage1);
          record.stage2_status = control::StageStatusName(c.decision.stage2);
          record.tau_out_steps = c.tau_out_steps;
          record.promise_half_width_mps2 = c.decision.box.size() > 1 ? c.decision.box[1] : 0.0;
          timing_csv.Write(k, m.spec->id, c.decision.stage1_ms, c.decision.stage2_ms, rpnc_ms);
          summary.dmpc_ms.push_back(c.decision.stage1_ms + c.decision.stage2_ms);
          if (c.decision.stage1 != control::StageStatus::kSolved) ++summary.fallbacks;
          if (c.prediction_failed) ++summary.prediction_failures;
          if (m.predecessor >= 0) {
            record.info_age_used = c.info_age_used;
            record.predicted_age_head = c.predicted_age_head;
            record.prediction_failed = c.prediction_failed ? 1 : 0;
          }
        }

        StepDeviation deviation;
        deviation.accel_mps2 = inputs[i];
        if (m.predecessor < 0) {
          const auto kk = static_cast<std::size_t>(k);
          const VehicleState& ref = m.reference.states[kk];
          deviation.position_error_m = observed[i].position_m - ref.position_m;
          deviation.speed_error_mps = observed[i].reading.speed_mps - ref.speed_mps;
          deviation.input_error_mps2 = inputs[i] - m.reference.inputs[kk];
          deviation.gap_m = kNan;
          record.gap_m = kNan;
          record.reference_accel_mps2 = m.reference.inputs[kk];
        } else {
          const auto pred = static_cast<std::size_t>(m.predecessor);
          const double gap_m = observed[pred].position_m - members[pred].spec->length_m - observed[i].position_m;
          deviation.position_error_m = gap_m - scenario.control.desired_gap_m;
          deviation.speed_error_mps = observed[pred].reading.speed_mps - observed[i].reading.speed_mps;
          deviation.input_error_mps2 = inputs[i];
          deviation.gap_m = gap_m;
          record.gap_m = gap_m;
          record.reference_accel_mps2 = kNan;
          const double excess = std::max(std::abs(deviation.position_error_m) - box.position_m,
                                         std::abs(deviation.speed_error_mps) - box.speed_mps);
          if (excess > 1e-6) {
            ++summary.bound_violations;
            summary.max_violation = std::max(summary.max_violation, excess);
          }
        }
        record.tracking_error = deviation.position_error_m;
        metrics.Add(i, deviation);
        steps_csv.Write(record);
      }

      // Step k's rows are whole: it counts as done even if SUMO fails below.
      summary.steps_done = k + 1;
      session.Step();
      if (scenario.sumo.loop) {
        for (const Member& m : members) session.ExtendLoopRoute(m.spec->id, scenario.sumo.route_edges);
      }
      progress.Update(k + 1);
    }
    RecordCollisions(session, scenario.steps, touching, summary.collisions);
  } catch (const RuntimeFailure& failure) {
    summary.failure = failure.what();
    finish();
    throw;
  }
  summary.completed = true;
  finish();
  return summary;
}

}  // namespace tandem::sim
