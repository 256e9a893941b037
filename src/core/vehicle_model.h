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
    return {x.position_m + t * x.speed_mps + 0.5 * t * t * accel_mps2,
            x.speed_mps + t * accel_mps2};
  }

  double step_length_s() const { return step_length_s_; }

 private:
  double step_length_s_;
};

}  // namespace tandem
