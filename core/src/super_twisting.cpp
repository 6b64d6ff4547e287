#include "fsmc/core/super_twisting.hpp"

#include <cmath>

#include "fsmc/core/sliding_mode.hpp"
#include "validation.hpp"

namespace fsmc {

void validate(const SuperTwistingSmcGains& gains, const std::string& field) {
  validate(gains.surface, field + ".surface");
  detail::require_non_negative(gains.k1, field + ".k1");
  detail::require_non_negative(gains.k2, field + ".k2");
}

SuperTwistingSmc::SuperTwistingSmc(ThirdOrderPlant model, SuperTwistingSmcGains gains, double sample_time_s)
    : model_(model), gains_(gains), sample_time_s_(sample_time_s) {
  validate(model_, "model");
  validate(gains_);
  detail::require_positive(sample_time_s_, "super_twisting.sample_time_s");
}

ControlOutput SuperTwistingSmc::compute(const ControlInput& input) noexcept {
  const double s = gains_.surface(tracking_error(input));
  const double u = equivalent_control(model_, gains_.surface, input) -
                   gains_.k1 * std::sqrt(std::abs(s)) * sign(s) + integral_;
  // v' = -k2 sgn(S), held over the coming sample like the command itself
  integral_ -= gains_.k2 * sign(s) * sample_time_s_;
  return {.u = u, .surface = s};
}

std::unique_ptr<Controller> SuperTwistingSmc::clone() const { return std::make_unique<SuperTwistingSmc>(*this); }

}  // namespace fsmc
