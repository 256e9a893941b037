#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/csv_writer.h"
#include "network/rpnc.h"

// The communication realm's files (docs/outputs.md): topology.json,
// packets.csv, hops.csv, and the network part of summary.json.
namespace tandem::sim {

void WriteTopologyJson(const std::filesystem::path& path, const network::Topology& topology);

// summary.json's packet counts, packet by packet as R-PNC retires them.
struct PacketTotals {
  int sent{}, scheduled{}, delivered{}, promised{}, on_time{}, on_time_by_schedule{};
  double published_delay{}, schedule_delay{};  // sums over the promised packets, in steps
  void Add(const network::RetiredPacket& packet);
};

// packets.csv and hops.csv, a row per retired record (RpncNetwork::Retire),
// each row flushed: a run that stops keeps what it wrote, and nothing of a
// finished packet stays in memory.
class NetworkFiles {
 public:
  NetworkFiles(const std::filesystem::path& dir, const network::RpncNetwork& network);
  void Write(const network::Retired& retired);
  const PacketTotals& totals() const { return totals_; }

 private:
  const network::RpncNetwork& network_;
  bool path_deadlines_;
  CsvWriter packets_;
  CsvWriter hops_;
  PacketTotals totals_;
};

// packets: {sent, delivered, promised, on_time, on_time_fraction, phi, ...}
// from the totals, counters, and solve-time statistics in milliseconds.
nlohmann::ordered_json NetworkSummary(const network::RpncNetwork& network, const PacketTotals& totals);

}  // namespace tandem::sim
