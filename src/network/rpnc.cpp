#include "network/rpnc.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "network/milp_blocks.h"
#include "network/publish.h"
#include "network/reliability.h"
#include "network/traffic.h"

namespace tandem::network {

RpncNetwork::RpncNetwork(Topology topology, RpncConfig config, std::uint64_t seed, std::unique_ptr<MilpSolver> solver)
    : topology_(std::move(topology)),
      config_(std::move(config)),
      channel_(config_.chain, static_cast<int>(topology_.links().size()), seed),
      solver_(std::move(solver)),
      state_(config_.flows.size()) {
  if (config_.horizon_steps < 1) throw std::invalid_argument("R-PNC horizon: expected >= 1 step");
  if (!(config_.phi > 0.0 && config_.phi < 1.0)) throw std::invalid_argument("R-PNC phi: expected a value in (0, 1)");
}

double RpncNetwork::SuccessFactor(int link) const {
  if (!config_.path_loss.enabled) return 1.0;
  const Link& l = topology_.links()[static_cast<std::size_t>(link)];
  const NodePosition& a = positions_.at(static_cast<std::size_t>(l.from));
  const NodePosition& b = positions_.at(static_cast<std::size_t>(l.to));
  return config_.path_loss.Factor(std::hypot(a.x_m - b.x_m, a.y_m - b.y_m));
}

bool RpncNetwork::AvailableNow(int link) const {
  return availability_.empty() || availability_[static_cast<std::size_t>(link)].front();
}

void RpncNetwork::Plan(int k, const std::vector<NodePosition>& positions, LinkAvailability availability) {
  if (positions.size() != topology_.nodes().size()) {
    throw std::invalid_argument("R-PNC positions: expected " + std::to_string(topology_.nodes().size()) + ", got " +
                                std::to_string(positions.size()));
  }
  if (k != planned_step_ + 1) {
    throw std::logic_error("R-PNC Plan: expected step " + std::to_string(planned_step_ + 1) + ", got " +
                           std::to_string(k));
  }
  if (!availability.empty()) {
    const bool shaped = availability.size() == topology_.links().size() &&
                        std::all_of(availability.begin(), availability.end(), [&](const std::vector<bool>& row) {
                          return row.size() == static_cast<std::size_t>(config_.horizon_steps);
                        });
    if (!shaped) throw std::invalid_argument("R-PNC availability: expected a row per link over the horizon");
  }
  const auto start = std::chrono::steady_clock::now();
  positions_ = positions;
  availability_ = std::move(availability);
  planned_step_ = k;
  CreatePackets(state_, config_, k);
  const std::vector<LinkForecast> forecasts = Forecasts();
  Schedule(k, ComputeRepetitions(forecasts), forecasts);
  std::vector<bool> available_now;
  if (!availability_.empty()) {
    for (std::size_t j = 0; j < availability_.size(); ++j) available_now.push_back(AvailableNow(static_cast<int>(j)));
  }
  StartBestEffortHops(state_, topology_, k, available_now);
  CheckCapacity(state_, topology_, k);
  state_.step_stats.back().plan_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::vector<Delivery> RpncNetwork::Send(int k, const std::vector<Message>& outbox) {
  if (k != planned_step_) {
    throw std::logic_error("R-PNC Send: expected step " + std::to_string(planned_step_) + ", got " + std::to_string(k));
  }
  if (!outbox.empty() && outbox.size() != config_.flows.size()) {
    throw std::invalid_argument("R-PNC outbox: expected " + std::to_string(config_.flows.size()) + " messages, got " +
                                std::to_string(outbox.size()));
  }
  // The packets sent at k are the last ones created.
  for (auto it = state_.packets.rbegin(); it != state_.packets.rend() && it->sent_step == k; ++it) {
    if (!outbox.empty()) it->payload = outbox[static_cast<std::size_t>(it->flow)];
  }
  std::vector<Delivery> delivered = Transmit(k);
  DropObsolete(state_);
  channel_.Advance();
  return delivered;
}

void RpncNetwork::Step(int k, const std::vector<NodePosition>& positions) {
  Plan(k, positions);
  Send(k, {});
}

RetiredPacket RpncNetwork::Judged(const PacketRecord& record) const {
  RetiredPacket judged{record, std::nullopt, std::nullopt};
  if (!record.predicted_arrival_step) return judged;
  // Information at least as new reached the receiver by the promise: it held
  // a sending step at least as late then (docs/method.md 1.5).
  const int schedule = *record.predicted_arrival_step;
  const int published = record.path_deadline_step ? std::min(*record.path_deadline_step, schedule) : schedule;
  judged.on_time = state_.held_at(record.flow, published) >= record.sent_step;
  judged.on_time_by_schedule = state_.held_at(record.flow, schedule) >= record.sent_step;
  return judged;
}

Retired RpncNetwork::Take(std::size_t packets, std::size_t hops) {
  Retired retired;
  for (std::size_t i = 0; i < packets; ++i) {
    retired.packets.push_back(Judged(state_.packets.front()));
    state_.packets.pop_front();
    ++state_.first_packet_id;
  }
  for (std::size_t i = 0; i < hops; ++i) {
    retired.hops.push_back(state_.hops.front());
    state_.hops.pop_front();
    ++state_.first_hop;
  }
  // A flow's later questions are about steps from the oldest packet kept on
  // (a promise is never before its sending step): older changes are moot.
  const int oldest = state_.packets.empty() ? planned_step_ + 1 : state_.packets.front().sent_step;
  for (auto& changes : state_.held_since) {
    while (changes.size() >= 2 && changes[1].first <= oldest) changes.pop_front();
  }
  return retired;
}

Retired RpncNetwork::Retire(int k) {
  if (k != planned_step_) throw std::logic_error("R-PNC Retire: expected step " + std::to_string(planned_step_));
  std::size_t packets = 0;
  for (const PacketRecord& p : state_.packets) {
    // Every delivery up to k + 1 is known after Send(k).
    const bool judged = !p.predicted_arrival_step || *p.predicted_arrival_step <= k + 1;
    if (p.outcome == PacketOutcome::kPending || !judged) break;
    ++packets;
  }
  int oldest_under_way = state_.next_hop();
  for (const InFlight& hop : state_.in_flight) oldest_under_way = std::min(oldest_under_way, hop.hop_record);
  return Take(packets, static_cast<std::size_t>(oldest_under_way - state_.first_hop));
}

Retired RpncNetwork::RetireAll() { return Take(state_.packets.size(), state_.hops.size()); }

std::vector<RetiredPacket> RpncNetwork::Unretired() const {
  std::vector<RetiredPacket> left;
  for (const PacketRecord& p : state_.packets) left.push_back(Judged(p));
  return left;
}

std::vector<LinkForecast> RpncNetwork::Forecasts() const {
  std::vector<LinkForecast> forecasts;
  forecasts.reserve(topology_.links().size());
  for (std::size_t j = 0; j < topology_.links().size(); ++j) {
    const int link = static_cast<int>(j);
    const Link& l = topology_.links()[j];
    forecasts.push_back({ScaleSuccess(channel_.chain(), SuccessFactor(link)), channel_.KnownDistribution(link),
                         availability_.empty() ? std::vector<bool>{} : availability_[j], l.latency_steps});
  }
  return forecasts;
}

RepetitionTable RpncNetwork::ComputeRepetitions(const std::vector<LinkForecast>& forecasts) const {
  const int horizon = config_.horizon_steps;
  RepetitionTable table(topology_.links().size(), std::vector<int>(static_cast<std::size_t>(horizon), 0));
  // phi is the end-to-end reliability of a delivery. A path through a base
  // station has two hops over independent channels, so each of its hops is
  // scheduled with sqrt(phi); a direct vehicle-to-vehicle hop with phi.
  const double phi_via_base_station = std::sqrt(config_.phi);
  for (std::size_t j = 0; j < table.size(); ++j) {
    const Link& link = topology_.links()[j];
    const bool touches_base_station = IsBaseStation(topology_, link.from) || IsBaseStation(topology_, link.to);
    const double phi_hop = touches_base_station ? phi_via_base_station : config_.phi;
    const LinkForecast& forecast = forecasts[j];
    // The steps from t on that the link exists for: a hop must end within
    // the horizon and before its link is gone (docs/method.md 1.7).
    std::vector<int> window(static_cast<std::size_t>(horizon) + 1, 0);
    for (int t = horizon - 1; t >= 0; --t) {
      const bool exists = forecast.available.empty() || forecast.available[static_cast<std::size_t>(t)];
      window[static_cast<std::size_t>(t)] = exists ? window[static_cast<std::size_t>(t) + 1] + 1 : 0;
    }
    if (link.wired()) {  // certain after its latency
      for (int t = 0; t < horizon; ++t) {
        if (window[static_cast<std::size_t>(t)] >= link.latency_steps)
          table[j][static_cast<std::size_t>(t)] = link.latency_steps;
      }
      continue;
    }
    Eigen::RowVectorXd pi = forecast.distribution;
    for (int t = 0; t < horizon; ++t) {
      // r_{k+t}^j with pi_{k+t} = pi_k P^t (docs/method.md 1.2, 1.3).
      const int attempts = window[static_cast<std::size_t>(t)];
      if (attempts > 0) {
        table[j][static_cast<std::size_t>(t)] = Repetitions(forecast.chain, pi, phi_hop, attempts).value_or(0);
      }
      pi = PredictDistribution(forecast.chain, pi, 1);
    }
  }
  return table;
}

namespace {

// The flow each MILP column plans for: the blocks of the flow-by-flow solve.
std::vector<int> FlowOfColumns(const ScheduleMilp& milp, const std::vector<PlanPacket>& plan) {
  std::vector<int> flow_of_column(static_cast<std::size_t>(milp.problem.columns()), 0);
  for (const HopVariable& h : milp.hops) {
    flow_of_column[static_cast<std::size_t>(h.column)] = plan[static_cast<std::size_t>(h.plan_packet)].flow;
  }
  for (const auto& [plan_packet, column] : milp.slacks) {
    flow_of_column[static_cast<std::size_t>(column)] = plan[static_cast<std::size_t>(plan_packet)].flow;
  }
  return flow_of_column;
}

}  // namespace

void RpncNetwork::Schedule(int k, const RepetitionTable& reps, const std::vector<LinkForecast>& forecasts) {
  const std::vector<PlanPacket> plan = CollectPlan(topology_, config_, state_, k);
  const ScheduleMilp milp =
      BuildScheduleMilp(topology_, config_, state_, k, reps, plan, Occupancy(topology_, config_, state_, k));
  // A contended cell makes the flows' solutions break a shared row, and the
  // blocks' time is lost: after a failure, wait 1, 2, 4 ... up to 32 steps
  // before trying again. Either way the schedule is the whole problem's.
  BlockSolve solve;
  if (config_.solve_by_flow && config_.merge_contended_flows) {
    solve = SolveByBlocks(milp.problem, FlowOfColumns(milp, plan), *solver_, Contention::kMergeBlocks,
                          config_.solve_threads);
  } else if (config_.solve_by_flow && k >= by_flow_retry_step_) {
    solve = SolveByBlocks(milp.problem, FlowOfColumns(milp, plan), *solver_, Contention::kSolveWhole,
                          config_.solve_threads);
    by_flow_backoff_ = solve.by_blocks || solve.blocks <= 1 ? 1 : std::min(2 * by_flow_backoff_, kMaxByFlowBackoff);
    if (!solve.by_blocks && solve.blocks > 1) by_flow_retry_step_ = k + by_flow_backoff_;
  } else {
    solve.result = solver_->Solve(milp.problem);
  }
  const MilpResult& result = solve.result;
  RpncStepStats stats;
  stats.by_flow = solve.by_blocks;
  stats.binaries = static_cast<int>(milp.hops.size());
  stats.rows = milp.problem.rows();
  stats.status = result.status;
  stats.branch_and_bound = !result.by_relaxation;
  stats.solve_ms = result.solve_time_s * 1e3;
  state_.step_stats.push_back(stats);
  ApplySchedule(state_, config_, k, plan, milp, result);
  PublishPredictions(state_, topology_, config_, k, forecasts);
}

std::vector<Delivery> RpncNetwork::Transmit(int k) {
  std::vector<Delivery> delivered;
  auto deliver = [&](PacketRecord& record) {
    Deliver(state_, record, k + 1);
    delivered.push_back({record.flow, record.destination, k + 1, record.payload});
  };
  std::vector<InFlight> still_flying;
  for (InFlight& hop : state_.in_flight) {
    const Link& link = topology_.links()[static_cast<std::size_t>(hop.link)];
    HopRecord& hop_record = state_.hop(hop.hop_record);
    PacketRecord& record = state_.packet(hop.packet);
    // A radio hop whose link is gone (its vehicle was handed over sooner
    // than its plans said) ends unsent: its reservation is freed, and its
    // promise, if any, is broken (docs/method.md 1.7).
    const bool gone = !link.wired() && !AvailableNow(hop.link);
    if (!gone) hop_record.attempts = ++hop.attempts;
    // A wired hop delivers at the end of its latency.
    const bool success = !gone && (link.wired() ? hop.attempts == hop.reserved_steps
                                                : channel_.AttemptSucceeds(hop.link, SuccessFactor(hop.link)));
    if (success) {
      hop_record.success_step = k;
      record.node = link.to;
      if (link.to == record.destination) deliver(record);
      continue;
    }
    if (!gone && hop.attempts < hop.reserved_steps) {
      still_flying.push_back(hop);
    } else if (!hop.best_effort) {
      // Every reserved attempt failed (probability <= 1 - phi): the promise
      // is broken, and its consistency constraint is deactivated.
      ++record.failures;
      ++state_.counters.consistency_deactivations;
      record.promise_active = false;
    }
  }
  state_.in_flight = std::move(still_flying);
  for (int id : state_.active) {
    PacketRecord& record = state_.packet(id);
    if (!record.scheduled() && *record.current_promise_step == k + 1) deliver(record);
  }
  state_.ForgetFinished();
  return delivered;
}

}  // namespace tandem::network
