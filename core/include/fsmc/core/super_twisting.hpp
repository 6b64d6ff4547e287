// Super-twisting sliding-mode control (Levant's second-order sliding mode), the modern answer to
// chattering, for comparison with the paper's fuzzy law:
//   u = u_eq - k1 |S|^(1/2) sgn(S) + v,   v' = -k2 sgn(S)
// u_eq is the equivalent control of eq. (4). The discontinuity is moved to v', so u itself is
// continuous and the sampled loop keeps |S| = O(h^2) instead of the classic law's O(h).
// With S' = b0 (u - u_eq) + d and |d'| <= L, finite-time convergence to S = S' = 0 needs
// b0 k2 > L and b0 k1 large enough (b0 k1 >= 1.5 sqrt(b0 k2) is the usual rule of thumb).
// k1 in V/(rad/s^2)^(1/2), k2 in V/s; v is integrated with the control period (forward Euler,
// exact for the held sign). v is an integrator: against a saturated actuator it would wind up and
// overshoot when the limit lets go, so it is kept within +-u_max (the usual anti-windup of the
// super-twisting law; with an unlimited actuator it is free).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "fsmc/core/controller.hpp"
#include "fsmc/core/sliding_mode.hpp"  // sign

namespace fsmc {

struct SuperTwistingSmcGains {
  SlidingSurface surface;
  double k1 = 0.3;   //!< V per (rad/s^2)^(1/2)
  double k2 = 20.0;  //!< V/s
};

void validate(const SuperTwistingSmcGains& gains, const std::string& field = "super_twisting");

class SuperTwistingSmc final : public Controller {
public:
  //! sample_time_s: the period v is integrated over; u_max: the actuator limit v is kept within.
  SuperTwistingSmc(ThirdOrderPlant model, SuperTwistingSmcGains gains, double sample_time_s,
                   double u_max = std::numeric_limits<double>::infinity());
  [[nodiscard]] ControlOutput compute(const ControlInput& input) noexcept override;
  void reset() noexcept override { integral_ = 0.0; }
  [[nodiscard]] std::unique_ptr<Controller> clone() const override;
  [[nodiscard]] std::string_view name() const noexcept override { return "super_twisting"; }
  [[nodiscard]] const SuperTwistingSmcGains& gains() const noexcept { return gains_; }

private:
  ThirdOrderPlant model_;
  SuperTwistingSmcGains gains_;
  double sample_time_s_;
  double u_max_;
  double integral_ = 0.0;  //!< v, V
};

//! Inline, as every law's (sliding_mode.hpp).
inline ControlOutput SuperTwistingSmc::compute(const ControlInput& input) noexcept {
  const double s = gains_.surface(tracking_error(input));
  const double u = equivalent_control(model_, gains_.surface, input) -
                   gains_.k1 * std::sqrt(std::abs(s)) * sign(s) + integral_;
  // v' = -k2 sgn(S), held over the coming sample like the command itself
  integral_ = std::clamp(integral_ - gains_.k2 * sign(s) * sample_time_s_, -u_max_, u_max_);
  return {.u = u, .surface = s};
}

}  // namespace fsmc
