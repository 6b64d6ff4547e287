#include "fsmc/core/pid.hpp"

#include <cmath>

#include "fsmc/core/gain_fields.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc {

void validate(const PidGains& gains, const std::string& field) {
  validate_fields(gains, pid_fields, field);
}

Pid::Pid(PidGains gains, double sample_time_s, double u_max, SlidingSurface reported_surface)
    : gains_(gains), sample_time_s_(sample_time_s), u_max_(u_max), reported_surface_(reported_surface) {
  validate(gains_);
  require_positive(sample_time_s_, "pid.sample_time_s");
  require_positive_or_infinite(u_max_, "pid.u_max");
}

ControlOutput Pid::compute(const ControlInput& input) noexcept {
  const TrackingError e = tracking_error(input);
  const double u = -(gains_.kp * e.position + gains_.ki * integral_ + gains_.kd * e.velocity);
  // Conditional integration: while the command is beyond the limit, stop integrating the error
  // that pushes it further out (an error e > 0 drives u negative).
  const bool saturated_low = u <= -u_max_ && e.position > 0.0;
  const bool saturated_high = u >= u_max_ && e.position < 0.0;
  if (!saturated_low && !saturated_high) integral_ += e.position * sample_time_s_;
  return {.u = u, .surface = reported_surface_(e)};
}

std::unique_ptr<Controller> Pid::clone() const { return std::make_unique<Pid>(*this); }

}  // namespace fsmc
