#pragma once

#include <vector>

#include "network/channel.h"
#include "network/rpnc.h"
#include "network/rpnc_config.h"

// Which base station serves each vehicle, and when it hands over
// (docs/method.md 1.7, Tandem's extension): an A3-like rule over the
// received quality of the path-loss curve, with a hysteresis, a
// time-to-trigger and an interruption of the radio at each handover.
namespace tandem::network {

struct HandoverConfig {
  double hysteresis_db{3.0};     // a neighbour must be this much better than the serving cell
  int time_to_trigger_steps{2};  // ... for this many steps in a row
  int interruption_steps{1};     // no radio link from the handover step on, for this many steps
};

// A vehicle's change of serving cell at `step` (station indices).
struct Handover {
  int step{};
  int vehicle{};
  int from{};
  int to{};
};

// 10 log10 of the curve's factor at this distance, computed without
// underflow far from the station. The curve is used whether or not path
// loss scales the channel, since a cell is chosen by its signal.
double ReceivedQualityDb(const PathLoss& curve, double distance_m);

struct CellAttachment {
  int serving{-1};  // station index; -1 before the first step or with no station in reach
  int candidate{-1};
  int candidate_steps{0};     // steps in a row the candidate has beaten the serving cell by the hysteresis
  int interrupted_until{-1};  // the radio is down at steps below this
  bool interrupted(int step) const { return step < interrupted_until; }
};

class ServingCells {
 public:
  // reach[v]: the stations vehicle v may attach to (the links built).
  ServingCells(std::vector<NodePosition> stations, std::vector<std::vector<int>> reach, PathLoss curve,
               HandoverConfig config);

  // Step k, for k = 0, 1, ... in order: a vehicle attaches at k = 0 to its
  // best station; then the A3 rule. Returns the handovers made at k.
  std::vector<Handover> Update(int k, const std::vector<NodePosition>& vehicles);
  // The serving station of every vehicle at k + t, t = 0..predicted.size()-1
  // ([v][t], -1 while interrupted), by the same rule along the predicted
  // positions (predicted[t][v]; predicted[0] is ignored: it is now).
  std::vector<std::vector<int>> Forecast(int k, const std::vector<std::vector<NodePosition>>& predicted) const;

  const std::vector<CellAttachment>& attachments() const { return attachments_; }
  const std::vector<NodePosition>& stations() const { return stations_; }

 private:
  // One step of the rule for vehicle v at `position`; true on a handover.
  bool StepVehicle(CellAttachment& a, std::size_t v, const NodePosition& position, int step) const;
  double Quality(std::size_t station, const NodePosition& position) const;

  std::vector<NodePosition> stations_;
  std::vector<std::vector<int>> reach_;
  PathLoss curve_;
  HandoverConfig config_;
  std::vector<CellAttachment> attachments_;
};

// The topology ahead as R-PNC plans on it (docs/method.md 1.7): a radio
// link exists at relative step t where its vehicle is served by its base
// station then (serving[v][t], -1: interrupted); wired links always. Node
// order as BuildCorridor's: the vehicles first.
LinkAvailability AvailabilityAhead(const Topology& topology, const std::vector<std::vector<int>>& serving);

}  // namespace tandem::network
