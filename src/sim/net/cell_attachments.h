#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/message.h"
#include "network/rpnc.h"
#include "network/serving_cells.h"
#include "sim/net/network_setup.h"
#include "sim/parts/plant.h"

namespace tandem::sim {

// A corridor's serving cells as R-PNC sees them (docs/method.md 1.7): each
// step, the handovers at the vehicles' positions now, and the topology
// ahead from where their own plans take them, as the availability of every
// link over the network horizon. Keeps handovers.csv and cells.csv.
class CellAttachments {
 public:
  CellAttachments(const Scenario& scenario, const NetworkSetup& setup);

  // Step k: the vehicles' observations now (member order) and the last
  // message each sent (empty before the first); returns the availability.
  network::LinkAvailability Plan(int k, const std::vector<VehicleObservation>& observed,
                                 const std::vector<Message>& last_sent, const network::Topology& topology);

  const std::vector<network::Handover>& handovers() const { return handovers_; }

  void WriteFiles(const std::filesystem::path& out_dir, const network::Topology& topology) const;
  nlohmann::ordered_json Summary() const;

 private:
  // Where each vehicle will be at k + t, t = 0..H-1 ([t][v]), driving its
  // last message's planned inputs, then at constant speed.
  std::vector<std::vector<network::NodePosition>> Ahead(int k, const std::vector<VehicleObservation>& observed,
                                                        const std::vector<Message>& last_sent) const;

  network::ServingCells cells_;
  int horizon_steps_{};
  double step_length_s_{};
  std::size_t vehicles_{};
  int interruption_steps_{};
  struct CellLoad {
    int attached{};
    int interrupted{};
  };
  std::vector<std::vector<CellLoad>> loads_;  // [step][cell]: cells x steps, a few bytes each
  long interrupted_vehicle_steps_{0};
  std::vector<network::Handover> handovers_;
  std::vector<network::Handover> first_attachments_;  // from = -1
};

}  // namespace tandem::sim
