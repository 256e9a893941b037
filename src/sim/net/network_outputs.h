#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "network/rpnc.h"

// The communication realm's files (docs/outputs.md): topology.json,
// packets.csv, hops.csv, and the network part of summary.json.
namespace tandem::sim {

void WriteTopologyJson(const std::filesystem::path& path, const network::Topology& topology);
void WritePacketsCsv(const std::filesystem::path& path, const network::RpncNetwork& network);
void WriteHopsCsv(const std::filesystem::path& path, const network::RpncNetwork& network);

// packets: {sent, delivered, promised, on_time, on_time_fraction, phi, ...},
// counters, and solve-time statistics in milliseconds.
nlohmann::ordered_json NetworkSummary(const network::RpncNetwork& network);

// Whether information at least as new as each packet reached its destination
// by the packet's first promised step (docs/method.md 1.5: only the newest
// information of a flow matters); nothing for a packet never promised.
// Per packet: whether information at least as new reached the receiver by
// its first promise (the path deadline where published, docs/method.md 1.6a;
// against_schedule: the schedule's promise); nothing for an unpromised one.
std::vector<std::optional<bool>> OnTime(const network::RpncNetwork& network, bool against_schedule = false);

}  // namespace tandem::sim
