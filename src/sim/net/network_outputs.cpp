#include "sim/net/network_outputs.h"

#include <fstream>
#include <map>

#include "core/atomic_file.h"
#include "core/csv_writer.h"
#include "core/errors.h"
#include "core/stats.h"

namespace tandem::sim {
namespace {

const char* KindName(network::NodeKind kind) {
  return kind == network::NodeKind::kBaseStation ? "base_station" : "vehicle";
}

void WriteJson(const std::filesystem::path& path, const nlohmann::ordered_json& json) {
  WriteFileAtomically(path, json.dump(2) + "\n");
}

CsvWriter::Row& AddOptional(CsvWriter::Row& row, const std::optional<int>& value) {
  return value ? row.Add(*value) : row.AddEmpty();
}

}  // namespace

void WriteTopologyJson(const std::filesystem::path& path, const network::Topology& topology) {
  nlohmann::ordered_json nodes = nlohmann::ordered_json::array();
  for (const auto& node : topology.nodes()) nodes.push_back({{"id", node.id}, {"kind", KindName(node.kind)}});
  nlohmann::ordered_json links = nlohmann::ordered_json::array();
  for (const auto& link : topology.links()) {
    links.push_back({{"id", link.id},
                     {"from", topology.nodes()[static_cast<std::size_t>(link.from)].id},
                     {"to", topology.nodes()[static_cast<std::size_t>(link.to)].id}});
  }
  nlohmann::ordered_json groups = nlohmann::ordered_json::array();
  for (const auto& group : topology.groups()) {
    nlohmann::ordered_json members = nlohmann::ordered_json::array();
    for (int j : group.links) members.push_back(topology.links()[static_cast<std::size_t>(j)].id);
    groups.push_back({{"id", group.id}, {"capacity", group.capacity}, {"links", members}});
  }
  WriteJson(path, {{"nodes", nodes}, {"links", links}, {"groups", groups}});
}

std::vector<std::optional<bool>> OnTime(const network::RpncNetwork& network, bool against_schedule) {
  // Per flow: sent step -> arrival step of every delivered packet.
  std::map<int, std::map<int, int>> arrivals;
  for (const auto& p : network.packets()) {
    if (p.arrival_step) arrivals[p.flow][p.sent_step] = *p.arrival_step;
  }
  std::vector<std::optional<bool>> on_time;
  for (const auto& p : network.packets()) {
    if (!p.predicted_arrival_step) {
      on_time.emplace_back();
      continue;
    }
    // The first promise the controllers were told: the path deadline where
    // R-PNC published one (docs/method.md 1.6a), else the schedule's.
    const int promised = p.path_deadline_step && !against_schedule
                             ? std::min(*p.path_deadline_step, *p.predicted_arrival_step)
                             : *p.predicted_arrival_step;
    bool met = false;
    const auto& flow = arrivals[p.flow];
    for (auto it = flow.lower_bound(p.sent_step); it != flow.end() && !met; ++it) {
      met = it->second <= promised;
    }
    on_time.emplace_back(met);
  }
  return on_time;
}

void WritePacketsCsv(const std::filesystem::path& path_of_file, const network::RpncNetwork& network) {
  // The path deadline is a column only where R-PNC publishes it, so that
  // the paper's per-hop runs keep their files.
  const bool path = network.config().reliability_split == network::ReliabilitySplit::kPath;
  std::vector<std::string> columns = {
      "packet_id",    "flow",        "origin",  "destination", "sent_step", "predicted_arrival_step",
      "arrival_step", "delay_steps", "on_time", "outcome",     "forced",    "pinned",
      "failures",     "relaxations"};
  if (path) columns.insert(columns.begin() + 6, "path_deadline_step");
  CsvWriter csv(path_of_file, columns);
  const auto& nodes = network.topology().nodes();
  const auto on_time = OnTime(network);
  for (std::size_t i = 0; i < network.packets().size(); ++i) {
    const auto& p = network.packets()[i];
    CsvWriter::Row row;
    row.Add(p.id).Add(network.config().flows[static_cast<std::size_t>(p.flow)].name);
    row.Add(nodes[static_cast<std::size_t>(p.origin)].id).Add(nodes[static_cast<std::size_t>(p.destination)].id);
    row.Add(p.sent_step);
    AddOptional(row, p.predicted_arrival_step);
    if (path) AddOptional(row, p.path_deadline_step);
    AddOptional(row, p.arrival_step);
    AddOptional(row, p.arrival_step ? std::optional<int>(*p.arrival_step - p.sent_step) : std::nullopt);
    on_time[i] ? row.Add(*on_time[i] ? 1 : 0) : row.AddEmpty();
    row.Add(network::PacketOutcomeName(p.outcome)).Add(p.forced ? 1 : 0).Add(p.pinned ? 1 : 0);
    row.Add(p.failures).Add(p.relaxations);
    csv.Write(row);
  }
}

void WriteHopsCsv(const std::filesystem::path& path, const network::RpncNetwork& network) {
  CsvWriter csv(
      path, {"packet_id", "link", "groups", "start_step", "reserved_steps", "attempts", "success_step", "best_effort"});
  const auto& topology = network.topology();
  for (const auto& hop : network.hops()) {
    const auto& link = topology.links()[static_cast<std::size_t>(hop.link)];
    std::string groups;
    for (int g : link.groups) groups += (groups.empty() ? "" : ";") + topology.groups()[static_cast<std::size_t>(g)].id;
    CsvWriter::Row row;
    row.Add(hop.packet_id).Add(link.id).Add(groups).Add(hop.start_step).Add(hop.reserved_steps).Add(hop.attempts);
    AddOptional(row, hop.success_step);
    row.Add(hop.best_effort ? 1 : 0);
    csv.Write(row);
  }
}

nlohmann::ordered_json NetworkSummary(const network::RpncNetwork& network) {
  int sent = 0, delivered = 0, promised = 0, met = 0, scheduled = 0, met_schedule = 0;
  // Sums of the first published and the schedule's promised delays.
  double published_delay = 0.0, schedule_delay = 0.0;
  const bool path = network.config().reliability_split == network::ReliabilitySplit::kPath;
  const auto on_time = OnTime(network);
  // Without path deadlines the published promise is the schedule's.
  const auto on_time_schedule = path ? OnTime(network, true) : on_time;
  for (std::size_t i = 0; i < network.packets().size(); ++i) {
    const auto& p = network.packets()[i];
    ++sent;
    delivered += p.arrival_step ? 1 : 0;
    scheduled += (p.pinned || p.forced) ? 0 : 1;
    if (on_time[i]) {
      ++promised;
      met += *on_time[i] ? 1 : 0;
      met_schedule += *on_time_schedule[i] ? 1 : 0;
      const int schedule = *p.predicted_arrival_step - p.sent_step;
      schedule_delay += schedule;
      published_delay += p.path_deadline_step ? std::min(schedule, *p.path_deadline_step - p.sent_step) : schedule;
    }
  }
  std::vector<double> solve_ms;
  int searched = 0;
  int by_flow = 0;
  for (const auto& s : network.step_stats()) {
    solve_ms.push_back(s.solve_ms);
    searched += s.branch_and_bound ? 1 : 0;
    by_flow += s.by_flow ? 1 : 0;
  }
  const auto& c = network.counters();
  nlohmann::ordered_json summary = {
      {"packets",
       {{"sent", sent},
        {"scheduled", scheduled},
        {"delivered", delivered},
        {"promised", promised},
        {"on_time", met},
        {"on_time_fraction",
         promised > 0 ? nlohmann::ordered_json(static_cast<double>(met) / promised) : nlohmann::ordered_json()},
        {"phi", network.config().phi},
        {"published_delay_mean_steps",
         promised > 0 ? nlohmann::ordered_json(published_delay / promised) : nlohmann::ordered_json()},
        {"consistency_deactivations", c.consistency_deactivations},
        {"consistency_relaxations", c.consistency_relaxations},
        {"superseded", c.superseded},
        {"skipped", c.skipped},
        {"best_effort_hops", c.best_effort_hops}}},
      {"schedule",
       {{"solver_fallbacks", c.solver_fallbacks},
        {"capacity_violations", c.capacity_violations},
        {"branch_and_bound_steps", searched},
        {"flow_by_flow_steps", by_flow},
        {"steps", network.step_stats().size()}}},
      {"solve_ms", {{"median", Median(solve_ms)}, {"p95", Quantile(solve_ms, 0.95)}, {"max", Quantile(solve_ms, 1.0)}}},
  };
  if (path) {
    // Published by the path deadline; the schedule's own promise beside it.
    auto& packets = summary["packets"];
    packets["reliability_split"] = "path";
    packets["on_time_by_schedule"] = met_schedule;
    packets["on_time_by_schedule_fraction"] =
        promised > 0 ? nlohmann::ordered_json(static_cast<double>(met_schedule) / promised) : nlohmann::ordered_json();
    packets["schedule_delay_mean_steps"] =
        promised > 0 ? nlohmann::ordered_json(schedule_delay / promised) : nlohmann::ordered_json();
  }
  return summary;
}

}  // namespace tandem::sim
