#include "fsmc/core/pid.hpp"

#include <cmath>

#include "fsmc/core/validation.hpp"

namespace fsmc {

Pid::Pid(PidGains gains, double sample_time_s, double u_max, SlidingSurface reported_surface)
    : gains_(gains), sample_time_s_(sample_time_s), u_max_(u_max), reported_surface_(reported_surface) {
  validate(gains_);
  require_positive(sample_time_s_, "pid.sample_time_s");
  require_positive_or_infinite(u_max_, "pid.u_max");
}

std::unique_ptr<Controller> Pid::clone() const { return std::make_unique<Pid>(*this); }

}  // namespace fsmc
