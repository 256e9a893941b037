#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

// The typed, validated form of a scenario file. docs/scenario.md documents
// every field; defaults live here, in one place. A Scenario is only ever made
// by LoadScenario, which checks it, so the rest of Tandem can trust it.
namespace tandem {

// SUMO's own outputs that a scenario can switch on; Tandem always writes
// fcd.xml and sumo.log.
struct SumoOutputs {
  bool tripinfo{false};  // tripinfo.xml (with emissions when `emission` is on too)
  bool emission{false};  // emission.xml, SUMO's HBEFA emission model per vehicle and step
};

struct SumoSetup {
  // A user's SUMO configuration (sumo.config), where the scenario names one:
  // the network, route and additional files, begin time and step length
  // come from it (docs/scenario.md). Absolute.
  std::optional<std::filesystem::path> config_file;
  std::filesystem::path network_file;    // absolute, resolved against the scenario's folder
  std::vector<std::string> route_edges;  // the edges a platoon drives, in order, unless it has its own route
  bool loop{false};                      // route_edges form a cycle, driven for as long as the run lasts
  // SUMO additional files (vehicle types, detectors, ...) and route files
  // (background traffic), absolute, loaded by SUMO as they are.
  std::vector<std::filesystem::path> additional_files;
  std::vector<std::filesystem::path> route_files;
  // Options passed to SUMO as they are, after Tandem's own; the options
  // Tandem controls are refused by the loader (docs/scenario.md).
  std::vector<std::string> extra_args;
  SumoOutputs outputs;
  double begin_s{0.0};  // SUMO's time at the run's first step (sumo.begin_s, or the configuration's begin)
};

struct VehicleSpec {
  std::string id;
  double length_m{5.0};
  double initial_position_m{0.0};  // front bumper, along the route from its start
  double initial_speed_mps{0.0};
  std::string vtype{};  // a SUMO vehicle type (from an additional file) it is a copy of; empty: SUMO's default
};

struct Platoon {
  std::string id;
  int lane{0};
  std::vector<std::string> route_edges;  // its own route; empty: the scenario's sumo.route
  std::vector<VehicleSpec> vehicles;     // platoon order: the leader first
};

struct InputBounds {
  double min_mps2{-4.0};
  double max_mps2{4.0};
};

// The box on x^i - x^{i-1} (docs/method.md 2.1), symmetric: |.| <= bound.
struct RelativeStateBounds {
  double position_m{10.0};
  double speed_mps{10.0};
};

// Weights of J1 (paper eq. V1, docs/method.md 2.7): Q_x = diag(position, speed),
// Q_u = input, Q_T = terminal_scale * Q_x.
struct CostWeights {
  double position{1.0};
  double speed{1.0};
  double input{0.1};
  double terminal_scale{1.0};
};

enum class PredecessorState { kMessage, kMeasured };

// What a follower assumes of its predecessor's input beyond the horizon of
// the message it plans with: 0 (the paper's reading) or the message's last
// planned input, held (an extension, docs/method.md 2.6a).
enum class BeyondHorizon { kZero, kHold };

// A follower's last check before it applies its plan (an extension,
// docs/method.md 2.6b): none (the paper), or the safety brake on its radar
// and its predecessor's promises, counting where they end on the
// predecessor braking at its limit from a step later (kEmergency: a brake
// shows on the radar a step late) or at once (kSound).
enum class SafetyBrake { kOff, kEmergency, kSound };

// Tandem's extension of the paper's method, the method `codesign`
// (docs/method.md 2.6a): each mechanism switchable alone, for ablation.
struct CodesignConfig {
  enum class Commitment { kLikely, kReliable, kNone };
  // What a codesign vehicle commits to with zero boxes: the steps before
  // its packet's likely arrival, the paper's phi-reliable ones, or none
  // (default: with the predecessor measured on board, a commitment only
  // costs the sender, docs/method.md 2.6a).
  Commitment commitment{Commitment::kNone};
  // The probability of arrival that defines the likely delay.
  double likely_quantile{0.5};
  // R-PNC publishes phi-reliable path deadlines in a codesign run
  // (network.reliability_split: path) whatever the scenario's split.
  bool path_deadlines{true};
  // A codesign follower holds its predecessor's last planned input beyond
  // the message's horizon whatever control.beyond_horizon says.
  bool hold_beyond_horizon{true};
  // A codesign follower measures its predecessor's state on board
  // (control.predecessor_state: measured) whatever that key says.
  bool measure_predecessor{true};
  // A codesign follower's safety brake where control.safety_brake is off.
  SafetyBrake safety_brake{SafetyBrake::kSound};
};

struct ControlConfig {
  int horizon_steps{5};
  double desired_gap_m{10.0};  // bumper-to-bumper gap that followers track
  // An extension (docs/method.md 2.4a): the DMPC followers track
  // desired_gap_m + time_headway_s * own speed; 0 is the paper's constant gap.
  double time_headway_s{0.0};
  InputBounds input_bounds;
  RelativeStateBounds relative_state_bounds;
  CostWeights weights;
  double leader_box_mps2{1.5};  // b_lead of docs/method.md 2.5
  // The disturbance feedback K of docs/method.md 2.4; false plans with K = 0
  // (an ablation: what the feedback, and so the predicted ages, are worth).
  bool disturbance_feedback{true};
  // How a follower knows its predecessor's current state: kMessage is the
  // paper's estimate (10), propagated from the message it plans with;
  // kMeasured (an extension, docs/method.md 2.3a) measures it on board, as
  // an ACC radar does, and keeps only the message's plan and boxes.
  PredecessorState predecessor_state{PredecessorState::kMessage};
  // For every DMPC method (codesign holds unless its own switch is off).
  BeyondHorizon beyond_horizon{BeyondHorizon::kZero};
  SafetyBrake safety_brake{SafetyBrake::kOff};  // every DMPC method's, where not off
  CodesignConfig codesign;
};

// One step of a piecewise-constant input reference: from `step` on, the
// reference is `accel_mps2`. The leader learns of it `announced_steps_ahead`
// steps before (0: without warning).
struct ReferenceStep {
  int step{0};
  double accel_mps2{0.0};
  int announced_steps_ahead{0};
};

enum class ReferenceKind { kSteps, kSinusoid };

// A leader's input reference. kSinusoid is Plexe's sinusoidal leader: a speed
// deviation of amplitude_mps * sin(2 pi f t) from start_step on, given as the
// acceleration that produces it.
struct ReferenceProfile {
  std::string vehicle;
  ReferenceKind kind{ReferenceKind::kSteps};
  std::vector<ReferenceStep> steps;  // kSteps, sorted by step
  double amplitude_mps{0.0};         // kSinusoid
  double frequency_hz{0.0};          // kSinusoid
  int start_step{0};                 // kSinusoid
};

// The PATH CACC of Rajamani (2006) as Plexe ships it; defaults are Plexe's.
struct CaccConfig {
  double c1{0.5};
  double xi{1.0};
  double omega_n_radps{0.2};
};

// Ploeg's CACC as Plexe ships it; defaults are Plexe's (SUMO's MSCFModel_CC).
struct PloegConfig {
  double headway_s{0.5};
  double kp{0.2};
  double kd{0.7};
  double standstill_m{2.0};
};

// The vehicles' actuation: a first-order lag between the commanded and the
// applied acceleration, a_k = a_{k-1} + T / (tau + T) (u_k - a_{k-1}), like
// Plexe's engine model; 0 (the default) is the paper's exact model.
struct VehicleDynamics {
  double actuator_lag_s{0.0};
};

enum class ChannelKind { kGilbertElliott, kIid };

// Success probability times a logistic path-loss factor
// 1 / (1 + exp((d - midpoint_m) / width_m)), so far senders do worse.
struct PathLossConfig {
  bool enabled{false};
  double midpoint_m{1000.0};
  double width_m{100.0};
};

struct ChannelConfig {
  ChannelKind kind{ChannelKind::kGilbertElliott};
  double p_success_good{0.95};
  double p_success_bad{0.30};
  double p_good_to_bad{0.05};
  double p_bad_to_good{0.20};
  PathLossConfig path_loss;
};

struct BaseStation {
  std::string id;
  double x_m{0.0};
  double y_m{0.0};
  int receiver_capacity{1};
  int transmitter_capacity{1};
};

struct FlowSpec {
  std::string from;
  std::string to;
  int period_steps{1};
  std::optional<int> fixed_delay_steps;  // pinned delay, as the paper pins tau^{2,3} = 1
};

// Forces the delay of the packet that flow (from, to) sends at sent_step.
struct ForcedDelay {
  std::string from;
  std::string to;
  int sent_step{0};
  int delay_steps{1};
};

// docs/method.md 1.3 and 1.6a: what R-PNC promises for a path through a
// base station.
enum class ReliabilitySplit { kPerHop, kPath };

// Serving cells and handover (docs/method.md 1.7, Tandem's extension): a
// vehicle's radio links go to its serving base station only, chosen by an
// A3-like rule over the path-loss curve's received quality.
struct CellsConfig {
  double hysteresis_db{3.0};
  int time_to_trigger_steps{2};
  int interruption_steps{1};
  // Radio links are built only to base stations within this distance of
  // the stretch of route a vehicle can reach in the run; unset: the
  // path-loss curve's midpoint + 5 widths (a factor below 0.7 %).
  std::optional<double> range_m;
};

// Wired links between base stations (docs/method.md 1.7).
struct BackhaulConfig {
  int capacity{8};  // packets each direction of a link carries at once
  int latency_steps{1};
  bool all_pairs{false};  // false: each base station to the next in network.base_stations, both ways
};

struct NetworkConfig {
  double phi{0.99};
  ReliabilitySplit reliability_split{ReliabilitySplit::kPerHop};
  int tau_bar_steps{4};
  int horizon_steps{10};
  bool v2v_links{false};
  std::vector<BaseStation> base_stations;
  std::optional<CellsConfig> cells;  // unset: every vehicle reaches every base station at every step
  BackhaulConfig backhaul;           // used with cells only
  ChannelConfig channel;
  std::vector<FlowSpec> flows;  // defaults to predecessor -> follower in every platoon
  std::vector<ForcedDelay> forced_delays;
};

struct Scenario {
  std::filesystem::path source_file;
  std::string name;
  std::string description;
  std::uint64_t seed{1};
  int steps{0};
  double step_length_s{0.3};
  SumoSetup sumo;
  std::vector<Platoon> platoons;
  std::vector<ReferenceProfile> references;
  ControlConfig control;
  CaccConfig cacc;
  PloegConfig ploeg;
  VehicleDynamics vehicle;
  NetworkConfig network;

  double duration_s() const { return steps * step_length_s; }
  // The edges a platoon drives: its own route, or the scenario's.
  const std::vector<std::string>& RouteOf(const Platoon& platoon) const {
    return platoon.route_edges.empty() ? sumo.route_edges : platoon.route_edges;
  }
};

}  // namespace tandem
