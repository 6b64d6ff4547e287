#include "fsmc/core/super_twisting.hpp"

#include <algorithm>
#include <cmath>

#include "fsmc/core/sliding_mode.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc {

SuperTwistingSmc::SuperTwistingSmc(ThirdOrderPlant model, SuperTwistingSmcGains gains, double sample_time_s,
                                   double u_max)
    : model_(model), gains_(gains), sample_time_s_(sample_time_s), u_max_(u_max) {
  validate(model_, "model");
  validate(gains_);
  require_positive(sample_time_s_, "super_twisting.sample_time_s");
  require_positive_or_infinite(u_max_, "super_twisting.u_max");
}

std::unique_ptr<Controller> SuperTwistingSmc::clone() const { return std::make_unique<SuperTwistingSmc>(*this); }

}  // namespace fsmc
