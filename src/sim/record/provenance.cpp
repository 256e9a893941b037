#include "sim/record/provenance.h"

#include <unistd.h>

#include <array>
#include <chrono>
#include <ctime>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/version.h"
#include "scenario/scenario_writer.h"

namespace tandem::sim {
namespace {

void WriteText(const std::filesystem::path& file, const std::string& text) { WriteFileAtomically(file, text); }

std::string UtcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::array<char, 32> text{};
  std::strftime(text.data(), text.size(), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text.data();
}

std::string HostName() {
  std::array<char, 256> name{};
  return gethostname(name.data(), name.size() - 1) == 0 ? std::string(name.data()) : std::string();
}

}  // namespace

void WriteProvenance(const std::filesystem::path& dir, const Scenario& scenario, const Provenance& p) {
  WriteText(dir / "scenario.resolved.yaml", ResolvedScenarioYaml(scenario));
  std::error_code error;
  const nlohmann::ordered_json json = {
      {"tandem_version", TandemVersion()},
      {"scenario", scenario.name},
      {"scenario_file", std::filesystem::absolute(scenario.source_file, error).string()},
      {"seed", scenario.seed},
      {"method", p.method},
      {"plant", p.plant},
      {"qp_backend", p.qp_backend},
      {"sumo", {{"backend", p.sumo_backend}, {"version", p.sumo_version}}},
      {"command_line", p.command_line},
      {"started_at_utc", UtcNow()},
      {"host", HostName()},
  };
  WriteText(dir / "provenance.json", json.dump(2) + "\n");
}

}  // namespace tandem::sim
