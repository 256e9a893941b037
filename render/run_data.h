#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

// A finished run folder, as its files tell it (docs/outputs.md).
namespace tandem::render {

struct VehicleTrace {
  std::string id;
  std::string platoon;
  bool leader{false};
  double length_m{5.0};
  // error_m: a follower's gap minus its desired gap, a leader's position
  // minus its reference position (gap_error_m / reference_error_m).
  std::vector<double> time_s, speed_mps, accel_mps2, gap_m, desired_gap_m, error_m, info_age, x_m, y_m, angle_deg,
      position_m;
};

// A corridor's serving cells (handovers.csv, cells.csv; docs/outputs.md).
struct AttachmentRow {
  int step{};
  std::string vehicle;
  std::string from;  // empty: the vehicle's first attachment
  std::string to;
};

struct CellLoadRow {
  int step{};
  std::string cell;
  int attached{};
  int interrupted{};
};

struct PacketRow {
  std::string flow;
  int sent_step{};
  std::optional<int> predicted_arrival_step;
  std::optional<int> arrival_step;
};

struct HopRow {
  int packet_id{};
  std::string link;
  std::vector<std::string> groups;
  int start_step{};
  int reserved_steps{};
  int attempts{};
  std::optional<int> success_step;
};

struct BaseStationPosition {
  std::string id;
  double x_m{};
  double y_m{};
};

struct RunData {
  std::filesystem::path dir;
  std::string scenario;
  std::string method;
  double step_length_s{0.3};
  int steps{};
  std::vector<VehicleTrace> vehicles;  // platoon order
  std::vector<PacketRow> packets;      // empty for cacc
  std::vector<HopRow> hops;
  std::vector<BaseStationPosition> base_stations;
  std::vector<AttachmentRow> attachments;  // empty unless the run had serving cells
  std::vector<CellLoadRow> cell_loads;
  int interruption_steps{};  // network_cells: a handover's radio down time, where known
  struct Cost {
    std::string id;
    double cost{};
    // summary.json's string measures of a follower (NaN for a leader or
    // where the file has none): its peak |spacing error| and that peak over
    // the one of the follower ahead.
    double peak_spacing_error_m{};
    double amplification{};
  };
  std::vector<Cost> costs;
  double total_cost{};
  std::optional<double> total_state_cost;  // the state-only measure, where summary.json has it
  struct Collision {
    int step{};
    std::string collider;
    std::string victim;
  };
  std::vector<Collision> collisions;  // summary.json's collision_events
};

// Reads steps.csv and summary.json, and packets.csv, hops.csv,
// handovers.csv and cells.csv where the run has them. Throws InputError naming the file and the column.
RunData ReadRun(const std::filesystem::path& dir);

struct ComparisonData {
  std::filesystem::path dir;
  std::string scenario;
  std::vector<RunData> runs;                         // in comparison.json's order
  std::map<std::string, std::vector<double>> paper;  // method -> per-vehicle costs, total last
};

// A compare folder: comparison.json and one run folder per method.
ComparisonData ReadComparison(const std::filesystem::path& dir);

}  // namespace tandem::render
