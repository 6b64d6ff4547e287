// The one small interface every control law implements: the measured state and the reference of
// one leg at one sample go in, the command u (V) comes out, with the sliding variable S for the trace.
//
// A controller may keep state between samples (the PID integral); reset() returns it to rest and
// clone() gives an independent copy, so the robot simulation can give every leg its own.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string_view>

#include "fsmc/core/plant.hpp"
#include "fsmc/core/sliding_surface.hpp"
#include "fsmc/core/trajectory.hpp"

namespace fsmc {

struct ControlInput {
  double time_s = 0.0;
  Eigen::Vector3d state = Eigen::Vector3d::Zero();  //!< measured y, y', y'' (rad, rad/s, rad/s^2)
  JointReference reference;                          //!< y_d and its derivatives up to the third
};

struct ControlOutput {
  double u = 0.0;        //!< command before the actuator limit, V
  double surface = 0.0;  //!< the law's sliding variable S (rad/s^2), for traces and metrics
};

class Controller {
public:
  virtual ~Controller() = default;
  [[nodiscard]] virtual ControlOutput compute(const ControlInput& input) noexcept = 0;
  virtual void reset() noexcept {}
  [[nodiscard]] virtual std::unique_ptr<Controller> clone() const = 0;
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;
};

// The two helpers below are inline because every law calls them once per sample, on the loop's
// critical path (state -> S -> u -> next state), where a call costs more than they do.

//! e, e', e'' of a control input.
[[nodiscard]] inline TrackingError tracking_error(const ControlInput& input) noexcept {
  return {.position = input.state[0] - input.reference.position,
          .velocity = input.state[1] - input.reference.velocity,
          .acceleration = input.state[2] - input.reference.acceleration};
}

//! The equivalent control of eq. (4), the part that cancels the model's own dynamics:
//! \f$ u_{eq} = \frac{1}{b_0}\left[\dddot y_d + a_2 \ddot y + a_1 \dot y + a_0 y - c_1 \ddot e - c_0 \dot e\right] \f$
//! (the paper writes \f$ a_2 \ddot y_d + a_2 \ddot e \f$ for \f$ a_2 \ddot y \f$). With it,
//! \f$ \dot S = b_0 (u - u_{eq}) + d \f$ for the model plant.
[[nodiscard]] inline double equivalent_control(const ThirdOrderPlant& model, const SlidingSurface& surface,
                                               const ControlInput& input) noexcept {
  const TrackingError e = tracking_error(input);
  const Eigen::Vector3d& x = input.state;
  // eq. (4), first bracket: cancel the model dynamics, impose e''' = -c1 e'' - c0 e'.
  return (input.reference.jerk + model.a2 * x[2] + model.a1 * x[1] + model.a0 * x[0] - surface.c1 * e.acceleration -
          surface.c0 * e.velocity) /
         model.b0;
}

}  // namespace fsmc
