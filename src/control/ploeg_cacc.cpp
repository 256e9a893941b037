#include "control/ploeg_cacc.h"

namespace tandem::control {

double PloegDesiredGap(const PloegGains& gains, double speed_mps) {
  return gains.standstill_m + gains.headway_s * speed_mps;
}

double PloegCommand(const PloegGains& g, const PloegInputs& in, double step_length_s) {
  // The same order of operations as Plexe, so that the peer test agrees to
  // rounding (tests/sim/cc_peer_test.cpp).
  const double derivative =
      1 / g.headway_s *
      (-in.previous_command_mps2 + g.kp * (in.gap_m - (g.standstill_m + g.headway_s * in.speed_mps)) +
       g.kd * (in.predecessor_speed_mps - in.speed_mps - g.headway_s * in.accel_mps2) + in.predecessor_accel_mps2);
  return in.previous_command_mps2 + derivative * step_length_s;
}

}  // namespace tandem::control
