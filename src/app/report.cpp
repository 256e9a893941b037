#include "app/report.h"

#include <cmath>
#include <iomanip>

#include "core/number_format.h"

namespace tandem::app {

void PrintRunReport(std::ostream& out, const sim::RunSummary& summary, const std::filesystem::path& out_dir) {
  out << summary.scenario << " / " << summary.method << ": " << summary.steps_done << " steps of "
      << FormatDouble(summary.step_length_s) << " s on " << summary.sumo_backend << " (" << summary.sumo_version << ")\n";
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
  out << "collisions: " << summary.collisions.size() << ", speed clamps: " << summary.speed_clamps
      << ", real-time factor: " << std::setprecision(1) << summary.real_time_factor << "x\n";
  out << "outputs: " << out_dir.string() << "/{steps.csv, summary.json, fcd.xml, sumo.log}\n";
  out.unsetf(std::ios::floatfield);
}

}  // namespace tandem::app
