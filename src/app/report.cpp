#include "app/report.h"

#include <cmath>
#include <iomanip>

#include "control/method.h"
#include "core/number_format.h"
#include "sim/compare.h"

namespace tandem::app {

void PrintRunReport(std::ostream& out, const sim::RunSummary& summary, const std::filesystem::path& out_dir) {
  out << summary.scenario << " / " << summary.method << ": " << summary.steps_done << " steps of "
      << FormatDouble(summary.step_length_s) << " s on "
      << (summary.plant == "model" ? std::string("the exact vehicle model")
                                   : summary.sumo_backend + " (" + summary.sumo_version + ")")
      << "\n";
  out << std::left << std::setw(12) << "vehicle" << std::right << std::setw(12) << "cost" << std::setw(14)
      << "rms e_p [m]" << std::setw(14) << "min gap [m]" << '\n';
  double total = 0.0;
  out << std::fixed << std::setprecision(2);
  for (const sim::VehicleMetrics& v : summary.vehicles) {
    total += v.cost;
    out << std::left << std::setw(12) << v.id << std::right << std::setw(12) << v.cost;
    if (v.is_leader) {
      out << std::setw(14) << "-" << std::setw(14) << "-";
    } else {
      out << std::setw(14) << v.rms_spacing_error_m << std::setw(14) << v.min_gap_m;
    }
    out << '\n';
  }
  out << std::left << std::setw(12) << "total" << std::right << std::setw(12) << total << '\n';
  out << "collisions: " << summary.collisions.size() << ", speed clamps: " << summary.health.speed_clamps
      << ", real-time factor: " << std::setprecision(1) << summary.real_time_factor << "x\n";
  const bool cells = summary.network && summary.network->contains("cells");
  if (cells) {
    const auto& c = summary.network->at("cells");
    out << "cells: " << c.at("cells").get<int>() << ", handovers: " << c.at("handovers").get<int>()
        << ", vehicle-steps without radio (handover interruptions): " << c.at("interrupted_vehicle_steps").get<long>()
        << '\n';
  }
  out << "outputs: " << out_dir.string()
      << "/{steps.csv, timing.csv, summary.json, provenance.json, scenario.resolved.yaml"
      << (summary.plant == "model" ? "" : ", fcd.xml, sumo.log, run.sumocfg")
      << (summary.network ? ", packets.csv, hops.csv, rpnc_timing.csv" : "")
      << (cells ? ", handovers.csv, cells.csv" : "") << "}\n";
  out.unsetf(std::ios::floatfield);
}

void PrintHealthWarnings(std::ostream& out, const sim::RunSummary& summary, const std::string& prefix) {
  for (const std::string& line : summary.health.Warnings()) out << "tandem: warning: " << prefix << line << "\n";
}

void PrintComparison(std::ostream& out, const Scenario& scenario, const std::vector<sim::RunSummary>& results,
                     const std::filesystem::path& out_dir, const std::string& plant) {
  out << scenario.name << ": " << scenario.steps << " steps of " << FormatDouble(scenario.step_length_s)
      << " s, plant: " << (plant == "model" ? "exact vehicle model" : "SUMO") << ", seed " << scenario.seed << "\n";
  const std::size_t vehicles = results.empty() ? 0 : results.front().vehicles.size();
  out << std::left << std::setw(22) << "method";
  for (std::size_t v = 0; v < vehicles; ++v) out << std::right << std::setw(11) << results.front().vehicles[v].id;
  out << std::setw(11) << "total" << std::setw(11) << "state" << std::setw(7) << "coll." << std::setw(7) << "fallb."
      << std::setw(7) << "viol."
      << "  information\n";
  out << std::fixed << std::setprecision(2);
  for (const sim::RunSummary& r : results) {
    out << std::left << std::setw(22) << ("tandem " + r.method) << std::right;
    for (const sim::VehicleMetrics& v : r.vehicles) out << std::setw(11) << v.cost;
    const auto method = control::ParseMethod(r.method);
    out << std::setw(11) << r.total_cost() << std::setw(11) << r.total_state_cost() << std::setw(7)
        << r.collisions.size() << std::setw(7) << r.fallbacks << std::setw(7) << r.bound_violations << "  "
        << (method ? control::MethodInformation(*method) : "") << '\n';
  }
  if (scenario.name == "paper") {
    for (const sim::PaperRow& row : sim::PaperTable()) {
      out << std::left << std::setw(22) << ("paper " + row.method) << std::right;
      for (double c : row.vehicles) out << std::setw(11) << c;
      out << std::setw(11) << row.total << '\n';
    }
  }
  for (const sim::RunSummary& r : results) {
    if (r.method != "worst-case") continue;
    for (const sim::RunSummary& p : results) {
      if (p.method == "predicted" && r.total_cost() > 0.0) {
        out << "predicted / worst-case total: " << std::setprecision(3) << p.total_cost() / r.total_cost() << "\n";
      }
    }
  }
  for (const sim::RunSummary& r : results) {
    const auto method = control::ParseMethod(r.method);
    if (!method || control::SpecOf(*method).controller != control::Controller::kPloeg) continue;
    out << std::setprecision(2) << r.method << " tracks its own time-headway gap ("
        << FormatDouble(scenario.ploeg.standstill_m) << " m + " << FormatDouble(scenario.ploeg.headway_s)
        << " s x speed); at the scenario's " << FormatDouble(scenario.control.desired_gap_m) << " m gap its total is "
        << r.total_cost_scenario_gap() << "\n";
  }
  out << "state: the same measure without its input term (docs/method.md 2.7)\n";
  out << "leader (" << (results.empty() ? "" : results.front().vehicles.front().id)
      << "): state and input deviation from its reference; input-only:";
  for (const sim::RunSummary& r : results)
    out << " " << r.method << " " << std::setprecision(2) << r.vehicles.front().input_cost;
  out << "\noutputs: " << out_dir.string() << "/{comparison.json, <method>/steps.csv, ...}\n";
  out.unsetf(std::ios::floatfield);
}
void PrintSweep(std::ostream& out, const Scenario& scenario, const std::vector<sim::SweepCell>& cells,
                const std::filesystem::path& out_dir) {
  out << scenario.name << ": total cost by input weight r and speed weight q_v (position weight "
      << FormatDouble(scenario.control.weights.position)
      << "), plant: " << (cells.empty() || cells.front().results.empty() ? "" : cells.front().results.front().plant)
      << "\n";
  out << std::right << std::setw(6) << "r" << std::setw(6) << "q_v";
  if (!cells.empty()) {
    for (const sim::RunSummary& r : cells.front().results) out << std::setw(12) << r.method;
  }
  out << std::setw(12) << "pred/wc" << '\n';
  for (const sim::SweepCell& cell : cells) {
    out << std::setw(6) << FormatDouble(cell.input_weight) << std::setw(6) << FormatDouble(cell.speed_weight);
    out << std::fixed << std::setprecision(2);
    double predicted = 0.0, worst = 0.0;
    for (const sim::RunSummary& r : cell.results) {
      out << std::setw(12) << r.total_cost();
      if (r.method == "predicted") predicted = r.total_cost();
      if (r.method == "worst-case") worst = r.total_cost();
    }
    out << std::setw(12) << std::setprecision(3) << (worst > 0.0 ? predicted / worst : 0.0) << '\n';
    out.unsetf(std::ios::floatfield);
  }
  out << "outputs: " << out_dir.string() << "/{sweep.json, r<r>_qv<q_v>/...}\n";
}

}  // namespace tandem::app
