#pragma once

namespace tandem::control {

// Ploeg's CACC (Ploeg et al., "Design and experimental evaluation of
// cooperative adaptive cruise control", ITSC 2011), as Plexe ships it in
// SUMO's CC car-following model: a constant time-headway spacing policy,
// desired gap = standstill + h v, with the predecessor's acceleration as
// feed-forward. Defaults are Plexe's (MSCFModel_CC: ploegH 0.5, ploegKp
// 0.2, ploegKd 0.7; the standstill distance is 2 m there, fixed in code).
struct PloegGains {
  double headway_s{0.5};
  double kp{0.2};
  double kd{0.7};
  double standstill_m{2.0};
};

// What a follower measures or receives at step k.
struct PloegInputs {
  double gap_m{};  // bumper to bumper, by radar
  double speed_mps{};
  double accel_mps2{};              // its own acceleration over the last step
  double predecessor_speed_mps{};   // by radar
  double predecessor_accel_mps2{};  // by V2V: the newest the follower holds
  double previous_command_mps2{};   // u_{k-1}: the law integrates its derivative
};

// The desired gap of the spacing policy at a speed.
double PloegDesiredGap(const PloegGains& gains, double speed_mps);

// u_k = u_{k-1} + T (1/h) (-u_{k-1} + kp (gap - (standstill + h v))
//                          + kd (v_pred - v - h a) + a_pred),
// the forward-Euler step of Ploeg's controller that Plexe takes. Not
// clipped; the caller applies the input bounds.
double PloegCommand(const PloegGains& gains, const PloegInputs& inputs, double step_length_s);

}  // namespace tandem::control
