#pragma once

#include <optional>
#include <vector>

#include "core/message.h"

namespace tandem::control {

// The safety brake (docs/method.md 2.6b, Tandem's extension): a follower's
// last check before it applies its plan, on what its radar measures now and
// what its predecessor promised.

// Kept, at the least, between a follower and its predecessor when both
// have braked to rest.
constexpr double kSafetyMarginM = 2.0;

struct SafetyBrakeParams {
  double step_s{0.3};
  double input_min_mps2{-4.0};  // every vehicle brakes this hard at most, and the follower can
  double margin_m{kSafetyMarginM};
};

// What the follower measures at step k, its gap (bumper to bumper), its own
// speed and its predecessor's, and the lowest inputs it counts on its
// predecessor to apply from k on (PredecessorLowestInputs); after them the
// predecessor may brake at its limit.
struct SafetyView {
  double gap_m{};
  double own_speed_mps{};
  double predecessor_speed_mps{};
  std::vector<double> predecessor_lowest_mps2;  // k, k+1, ...
};

// The predecessor's lowest inputs from step k on by the newest message its
// follower holds: the lower ends of the boxes, ū − b (never below the input
// bound), while it is seen keeping them (`measured_accel_mps2`, what it
// applied over the last step, within the box it promised for that step).
// Where they end, or from k once it broke a promise, it may brake at its
// limit; but not under `sound`, for the first such step it is counted on to
// brake no harder than it is seen braking now (not at all when it is not
// braking): a brake it starts there shows on the radar and in its brake
// lights a step later, and the follower answers it then.
std::vector<double> PredecessorLowestInputs(const Message& message, int k, double measured_accel_mps2,
                                            double input_min_mps2, bool sound);

// The smallest gap, over every later moment, when the follower applies
// `input_mps2` for this step and brakes at its limit from the next step on,
// while its predecessor applies its lowest inputs and then brakes at its
// limit; both stay at rest once there.
double SmallestGapAhead(const SafetyView& view, double input_mps2, const SafetyBrakeParams& params);

// The largest input not above `planned_mps2` after which SmallestGapAhead
// keeps the margin; nothing when the planned input already does, the input
// bound when no input does (the hardest the vehicle can brake).
std::optional<double> SafetyBrake(const SafetyView& view, double planned_mps2, const SafetyBrakeParams& params);

}  // namespace tandem::control
