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

void PacketTotals::Add(const network::RetiredPacket& packet) {
  const network::PacketRecord& p = packet.record;
  ++sent;
  delivered += p.arrival_step ? 1 : 0;
  scheduled += (p.pinned || p.forced) ? 0 : 1;
  if (!packet.on_time) return;
  ++promised;
  on_time += *packet.on_time ? 1 : 0;
  on_time_by_schedule += *packet.on_time_by_schedule ? 1 : 0;
  const int schedule = *p.predicted_arrival_step - p.sent_step;
  schedule_delay += schedule;
  published_delay += p.path_deadline_step ? std::min(schedule, *p.path_deadline_step - p.sent_step) : schedule;
}

namespace {

// The path deadline is a column only where R-PNC publishes it, so that the
// paper's per-hop runs keep their files.
std::vector<std::string> PacketColumns(bool path_deadlines) {
  std::vector<std::string> columns = {
      "packet_id",    "flow",        "origin",  "destination", "sent_step", "predicted_arrival_step",
      "arrival_step", "delay_steps", "on_time", "outcome",     "forced",    "pinned",
      "failures",     "relaxations"};
  if (path_deadlines) columns.insert(columns.begin() + 6, "path_deadline_step");
  return columns;
}

}  // namespace

NetworkFiles::NetworkFiles(const std::filesystem::path& dir, const network::RpncNetwork& network)
    : network_(network),
      path_deadlines_(network.config().reliability_split == network::ReliabilitySplit::kPath),
      packets_(dir / "packets.csv", PacketColumns(path_deadlines_)),
      hops_(dir / "hops.csv", {"packet_id", "link", "groups", "start_step", "reserved_steps", "attempts",
                               "success_step", "best_effort"}) {}

void NetworkFiles::Write(const network::Retired& retired) {
  const auto& nodes = network_.topology().nodes();
  for (const network::RetiredPacket& packet : retired.packets) {
    const network::PacketRecord& p = packet.record;
    totals_.Add(packet);
    CsvWriter::Row row;
    row.Add(p.id).Add(network_.config().flows[static_cast<std::size_t>(p.flow)].name);
    row.Add(nodes[static_cast<std::size_t>(p.origin)].id).Add(nodes[static_cast<std::size_t>(p.destination)].id);
    row.Add(p.sent_step);
    AddOptional(row, p.predicted_arrival_step);
    if (path_deadlines_) AddOptional(row, p.path_deadline_step);
    AddOptional(row, p.arrival_step);
    AddOptional(row, p.arrival_step ? std::optional<int>(*p.arrival_step - p.sent_step) : std::nullopt);
    packet.on_time ? row.Add(*packet.on_time ? 1 : 0) : row.AddEmpty();
    row.Add(network::PacketOutcomeName(p.outcome)).Add(p.forced ? 1 : 0).Add(p.pinned ? 1 : 0);
    row.Add(p.failures).Add(p.relaxations);
    packets_.Write(row);
  }
  const auto& topology = network_.topology();
  for (const network::HopRecord& hop : retired.hops) {
    const auto& link = topology.links()[static_cast<std::size_t>(hop.link)];
    std::string groups;
    for (int g : link.groups) groups += (groups.empty() ? "" : ";") + topology.groups()[static_cast<std::size_t>(g)].id;
    CsvWriter::Row row;
    row.Add(hop.packet_id).Add(link.id).Add(groups).Add(hop.start_step).Add(hop.reserved_steps).Add(hop.attempts);
    AddOptional(row, hop.success_step);
    row.Add(hop.best_effort ? 1 : 0);
    hops_.Write(row);
  }
}

nlohmann::ordered_json NetworkSummary(const network::RpncNetwork& network, const PacketTotals& t) {
  const bool path = network.config().reliability_split == network::ReliabilitySplit::kPath;
  const int promised = t.promised;
  const int met = t.on_time;
  const int met_schedule = t.on_time_by_schedule;
  const double published_delay = t.published_delay;
  const double schedule_delay = t.schedule_delay;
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
       {{"sent", t.sent},
        {"scheduled", t.scheduled},
        {"delivered", t.delivered},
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
