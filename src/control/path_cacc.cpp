#include "control/path_cacc.h"

#include <algorithm>
#include <cmath>

namespace tandem::control {

double PathCaccAcceleration(const PathCaccGains& gains, const PathCaccInputs& in, double desired_gap_m) {
  const double c1 = gains.c1;
  const double wn = gains.omega_n_radps;
  const double root = gains.xi + std::sqrt(std::max(0.0, gains.xi * gains.xi - 1.0));
  const double a1 = 1.0 - c1;
  const double a2 = c1;
  const double a3 = -(2.0 * gains.xi - c1 * root) * wn;
  const double a4 = -c1 * root * wn;
  const double a5 = -wn * wn;
  const double spacing_error_m = in.position_m - in.predecessor_position_m + in.predecessor_length_m + desired_gap_m;
  const double speed_error_mps = in.speed_mps - in.predecessor_speed_mps;
  return a1 * in.predecessor_accel_mps2 + a2 * in.leader_accel_mps2 + a3 * speed_error_mps +
         a4 * (in.speed_mps - in.leader_speed_mps) + a5 * spacing_error_m;
}

}  // namespace tandem::control
