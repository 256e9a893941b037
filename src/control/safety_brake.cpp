#include "control/safety_brake.h"

#include <algorithm>
#include <cmath>

namespace tandem::control {
namespace {

// Each step is followed in this many parts, so that a smallest gap between
// two step ends is seen to within a few centimetres.
constexpr int kPartsPerStep = 10;
// What a plant applied may differ from a promised input by rounding.
constexpr double kPromiseToleranceMps2 = 1e-6;
// Far beyond any stop from a road's speeds: the loop's guard.
constexpr std::size_t kMaxSteps = 100000;

struct Motion {
  double speed_mps{};
  // Drives `dt` at `accel_mps2`, resting once at rest; returns the distance.
  double Drive(double accel_mps2, double dt) {
    if (speed_mps + accel_mps2 * dt >= 0.0) {
      const double distance = speed_mps * dt + accel_mps2 * dt * dt / 2.0;
      speed_mps += accel_mps2 * dt;
      return distance;
    }
    const double distance = speed_mps * speed_mps / (2.0 * -accel_mps2);
    speed_mps = 0.0;
    return distance;
  }
};

}  // namespace

std::vector<double> PredecessorLowestInputs(const Message& message, int k, double measured_accel_mps2,
                                            double input_min_mps2, bool sound) {
  std::vector<double> lowest;
  auto lowest_at = [&](int step) {
    const std::size_t l = static_cast<std::size_t>(step - message.sent_step);
    return std::max(input_min_mps2, message.plan[l] - (l < message.box.size() ? message.box[l] : 0.0));
  };
  const int last = message.sent_step + static_cast<int>(message.plan.size()) - 1;
  const bool covers_last_step = k - 1 >= message.sent_step && k - 1 <= last;
  const bool kept = !covers_last_step || measured_accel_mps2 >= lowest_at(k - 1) - kPromiseToleranceMps2;
  if (kept) {
    for (int step = std::max(k, message.sent_step); step <= last; ++step) lowest.push_back(lowest_at(step));
  }
  // The first step nothing holds: a brake the predecessor starts there
  // shows on the radar a step later.
  if (!sound) lowest.push_back(std::max(input_min_mps2, std::min(0.0, measured_accel_mps2)));
  return lowest;
}

double SmallestGapAhead(const SafetyView& view, double input_mps2, const SafetyBrakeParams& params) {
  const double dt = params.step_s / kPartsPerStep;
  const double brake = params.input_min_mps2;
  Motion own{std::max(0.0, view.own_speed_mps)}, ahead{std::max(0.0, view.predecessor_speed_mps)};
  double gap = view.gap_m, smallest = view.gap_m;
  const std::size_t promised = view.predecessor_lowest_mps2.size();
  for (std::size_t n = 0; n < kMaxSteps; ++n) {
    const double own_accel = n == 0 ? input_mps2 : brake;
    const double ahead_accel = n < promised ? view.predecessor_lowest_mps2[n] : brake;
    for (int part = 0; part < kPartsPerStep; ++part) {
      gap += ahead.Drive(ahead_accel, dt) - own.Drive(own_accel, dt);
      smallest = std::min(smallest, gap);
    }
    // From here both brake at their limit: the gap only shrinks while the
    // follower is the faster, and stops shrinking once it rests.
    const bool both_settled = n + 1 >= promised;
    if (both_settled && (own.speed_mps == 0.0 || own.speed_mps <= ahead.speed_mps)) break;
  }
  return smallest;
}

std::optional<double> SafetyBrake(const SafetyView& view, double planned_mps2, const SafetyBrakeParams& params) {
  // A vehicle that cannot brake has no brake to apply.
  if (params.input_min_mps2 >= 0.0 || planned_mps2 <= params.input_min_mps2) return std::nullopt;
  if (SmallestGapAhead(view, planned_mps2, params) >= params.margin_m) return std::nullopt;
  double safe = params.input_min_mps2, unsafe = planned_mps2;
  if (SmallestGapAhead(view, safe, params) < params.margin_m) return safe;
  // The smallest gap falls as the input rises: bisect to a micrometre per
  // second squared.
  while (unsafe - safe > 1e-6) {
    const double mid = (safe + unsafe) / 2.0;
    (SmallestGapAhead(view, mid, params) >= params.margin_m ? safe : unsafe) = mid;
  }
  return safe;
}

}  // namespace tandem::control
