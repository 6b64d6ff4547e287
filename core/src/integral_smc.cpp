#include "fsmc/core/integral_smc.hpp"

#include "fsmc/core/validation.hpp"

namespace fsmc {

IntegralSmc::IntegralSmc(ThirdOrderPlant model, IntegralSmcGains gains, double sample_time_s, double u_max)
    : model_(model), gains_(gains), sample_time_s_(sample_time_s), u_max_(u_max) {
  validate(model_, "model");
  validate(gains_);
  require_positive(sample_time_s_, "integral.sample_time_s");
  require_positive_or_infinite(u_max_, "integral.u_max");
}

std::unique_ptr<Controller> IntegralSmc::clone() const { return std::make_unique<IntegralSmc>(*this); }

}  // namespace fsmc
