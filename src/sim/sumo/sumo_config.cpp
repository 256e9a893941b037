#include "sim/sumo/sumo_config.h"

#include <fstream>
#include <set>
#include <sstream>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/markup.h"
#include "core/number_format.h"
#include "sim/sumo/sumo_plant.h"

namespace tandem::sim {
namespace {

std::string ColourText(Rgb colour) {
  return std::to_string(colour.r) + "," + std::to_string(colour.g) + "," + std::to_string(colour.b);
}

void WriteVehicles(const std::filesystem::path& file, const Scenario& scenario, const std::vector<Member>& members) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- The platoons of scenario '" << EscapeMarkup(scenario.name)
      << "' as Tandem inserts them. -->\n<routes>\n";
  for (const Member& m : members) {
    // The types Tandem makes: the vehicle's length, no minimum gap, and no
    // driver imperfection (sim/sumo_backend_impl.inc sets the same).
    out << "  <vType id=\"" << EscapeMarkup(SumoTypeId(*m.spec)) << "\" length=\"" << FormatDouble(m.spec->length_m)
        << "\" minGap=\"0\" tau=\"0.01\" accel=\"10\" decel=\"10\" emergencyDecel=\"10\" sigma=\"0\""
        << " speedFactor=\"1\" speedDev=\"0\"/>\n";
  }
  std::set<std::string> routes;
  for (const Member& m : members) {
    const std::string id = SumoRouteId(*m.platoon);
    if (!routes.insert(id).second) continue;
    std::string edges;
    for (const std::string& edge : SumoRouteEdges(scenario, *m.platoon)) edges += (edges.empty() ? "" : " ") + edge;
    out << "  <route id=\"" << EscapeMarkup(id) << "\" edges=\"" << EscapeMarkup(edges) << "\"/>\n";
  }
  for (const Member& m : members) {
    const std::string type = m.spec->vtype.empty() ? SumoTypeId(*m.spec) : m.spec->vtype;
    out << "  <vehicle id=\"" << EscapeMarkup(m.spec->id) << "\" type=\"" << EscapeMarkup(type) << "\" route=\""
        << EscapeMarkup(SumoRouteId(*m.platoon)) << "\" depart=\"0\" departLane=\"" << m.platoon->lane
        << "\" departPos=\"" << FormatDouble(m.spec->initial_position_m) << "\" departSpeed=\""
        << FormatDouble(m.spec->initial_speed_mps) << "\" color=\"" << ColourText(PlatoonColour(scenario, *m.platoon))
        << "\"/>\n";
  }
  out << "</routes>\n";
  WriteFileAtomically(file, out.str());
}

}  // namespace

void WriteSumoConfig(const std::filesystem::path& dir, const Scenario& scenario, const std::vector<Member>& members,
                     const SumoOptions& options) {
  WriteVehicles(dir / "vehicles.rou.xml", scenario, members);
  SumoOptions world = options;
  world.fcd_output.reset();
  world.log_file.reset();
  world.tripinfo_output.reset();
  world.emission_output.reset();
  world.quiet = false;
  world.route_files.insert(world.route_files.begin(), "vehicles.rou.xml");
  const std::vector<std::string> args = SumoArguments(world);
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- The SUMO side of a Tandem run of '" << EscapeMarkup(scenario.name)
      << "'; open with sumo-gui -c run.sumocfg. -->\n<configuration>\n";
  // "--name value" pairs; a name followed by another name is a switch.
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i].rfind("--", 0) != 0) continue;
    const bool has_value = i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0;
    out << "  <" << EscapeMarkup(args[i].substr(2)) << " value=\"" << EscapeMarkup(has_value ? args[i + 1] : "true")
        << "\"/>\n";
  }
  out << "  <end value=\"" << FormatDouble((scenario.steps + 1) * scenario.step_length_s) << "\"/>\n</configuration>\n";
  WriteFileAtomically(dir / "run.sumocfg", out.str());
}

}  // namespace tandem::sim
