// The PID baseline engineers would use on a servo: u = -(kp e + ki \int e dt + kd e'), e = y - y_d,
// with the integral frozen while the actuator is saturated in the direction it pushes
// (conditional integration, the usual anti-windup). kp in V/rad, ki in V/(rad s), kd in V s/rad.
//
// It reports as its "surface" the scenario's S for the same error, so that traces compare like with
// like across controllers; S plays no part in the PID law.
#pragma once

#include <limits>

#include "fsmc/core/controller.hpp"

namespace fsmc {

struct PidGains {
  double kp = 1500.0;
  double ki = 30000.0;
  double kd = 0.0;
};

void validate(const PidGains& gains, const std::string& field = "pid");

class Pid final : public Controller {
public:
  //! sample_time_s: the period of the integral's rectangle rule; u_max: the actuator limit for anti-windup.
  Pid(PidGains gains, double sample_time_s, double u_max = std::numeric_limits<double>::infinity(),
      SlidingSurface reported_surface = {});
  [[nodiscard]] ControlOutput compute(const ControlInput& input) noexcept override;
  void reset() noexcept override { integral_ = 0.0; }
  [[nodiscard]] std::unique_ptr<Controller> clone() const override;
  [[nodiscard]] std::string_view name() const noexcept override { return "pid"; }
  [[nodiscard]] const PidGains& gains() const noexcept { return gains_; }

private:
  PidGains gains_;
  double sample_time_s_;
  double u_max_;
  SlidingSurface reported_surface_;
  double integral_ = 0.0;  //!< \int e dt up to the current sample, rad s
};

//! Inline, as every law's (sliding_mode.hpp).
inline ControlOutput Pid::compute(const ControlInput& input) noexcept {
  const TrackingError e = tracking_error(input);
  const double u = -(gains_.kp * e.position + gains_.ki * integral_ + gains_.kd * e.velocity);
  // Conditional integration: while the command is beyond the limit, stop integrating the error
  // that pushes it further out (an error e > 0 drives u negative).
  const bool saturated_low = u <= -u_max_ && e.position > 0.0;
  const bool saturated_high = u >= u_max_ && e.position < 0.0;
  if (!saturated_low && !saturated_high) integral_ += e.position * sample_time_s_;
  return {.u = u, .surface = reported_surface_(e)};
}

}  // namespace fsmc
