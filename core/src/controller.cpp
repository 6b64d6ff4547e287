#include "fsmc/core/controller.hpp"

namespace fsmc {

TrackingError tracking_error(const ControlInput& input) noexcept {
  return {.position = input.state[0] - input.reference.position,
          .velocity = input.state[1] - input.reference.velocity,
          .acceleration = input.state[2] - input.reference.acceleration};
}

double equivalent_control(const ThirdOrderPlant& model, const SlidingSurface& surface,
                          const ControlInput& input) noexcept {
  const TrackingError e = tracking_error(input);
  const Eigen::Vector3d& x = input.state;
  // eq. (4), first bracket: cancel the model dynamics, impose e''' = -c1 e'' - c0 e'.
  return (input.reference.jerk + model.a2 * x[2] + model.a1 * x[1] + model.a0 * x[0] -
          surface.c1 * e.acceleration - surface.c0 * e.velocity) /
         model.b0;
}

}  // namespace fsmc
