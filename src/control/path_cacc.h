#pragma once

namespace tandem::control {

// Gains of the PATH CACC (Rajamani, "Vehicle Dynamics and Control", 2nd ed.,
// 2012, sec. 7.8; the "CACC" controller that Plexe ships, Segata et al. 2014).
// Defaults are Plexe's.
struct PathCaccGains {
  double c1{0.5};             // weight of the leader's acceleration against the predecessor's
  double xi{1.0};             // damping ratio
  double omega_n_radps{0.2};  // bandwidth
};

// What a follower measures or receives at step k, in route coordinates
// (positions are front bumpers along the route).
struct PathCaccInputs {
  double position_m{};
  double speed_mps{};
  double predecessor_position_m{};
  double predecessor_length_m{};
  double predecessor_speed_mps{};
  double predecessor_accel_mps2{};
  double leader_speed_mps{};
  double leader_accel_mps2{};
};

// The constant-spacing PATH law
//   u_i = a1 u_{i-1} + a2 u_0 + a3 de_i + a4 (v_i - v_0) + a5 e_i,
//   e_i = p_i - p_{i-1} + l_{i-1} + gap_desired,  de_i = v_i - v_{i-1},
//   a1 = 1 - C1, a2 = C1, a3 = -(2 xi - C1 (xi + sqrt(xi^2 - 1))) wn,
//   a4 = -C1 (xi + sqrt(xi^2 - 1)) wn, a5 = -wn^2.
// The result is not clipped; the caller applies the input bounds.
double PathCaccAcceleration(const PathCaccGains& gains, const PathCaccInputs& inputs, double desired_gap_m);

}  // namespace tandem::control
