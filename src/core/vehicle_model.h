#pragma once

namespace tandem {

// The state of one vehicle in the control model: x = [position, speed].
struct VehicleState {
  double position_m{0.0};
  double speed_mps{0.0};
};

// The exact discrete-time vehicle model of docs/method.md 2.1:
//   x_{k+1} = A x_k + B u_k,  A = [[1, T], [0, 1]],  B = [T^2/2, T].
// SUMO's ballistic position update is this same model.
class DoubleIntegrator {
 public:
  explicit DoubleIntegrator(double step_length_s) : step_length_s_(step_length_s) {}

  VehicleState Step(const VehicleState& x, double accel_mps2) const {
    const double t = step_length_s_;
    return {x.position_m + t * x.speed_mps + 0.5 * t * t * accel_mps2, x.speed_mps + t * accel_mps2};
  }

  double step_length_s() const { return step_length_s_; }

 private:
  double step_length_s_;
};

// The first-order lag between a vehicle's commanded and applied
// acceleration, a_k = alpha u_k + (1 - alpha) a_{k-1}, alpha = T / (tau + T),
// as Plexe's engine model; tau = 0 applies the command as it is.
class ActuatorLag {
 public:
  ActuatorLag(double tau_s, double step_length_s) : alpha_(step_length_s / (tau_s + step_length_s)) {}

  double Apply(double command_mps2) {
    applied_mps2_ = alpha_ == 1.0 ? command_mps2 : alpha_ * command_mps2 + (1.0 - alpha_) * applied_mps2_;
    return applied_mps2_;
  }
  // What the plant applied in the end (after, say, a stop at zero speed).
  void Correct(double applied_mps2) { applied_mps2_ = applied_mps2; }
  double applied_mps2() const { return applied_mps2_; }

 private:
  double alpha_;
  double applied_mps2_{0.0};
};

}  // namespace tandem
