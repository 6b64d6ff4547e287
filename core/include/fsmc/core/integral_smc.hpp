// Integral sliding mode: the boundary-layer law on a surface that also weighs the integral of the
// error,
//   S_I = e'' + c1 e' + c0 e + ci I,   I = \int e dt,
//   u   = u_eq - ci e / b0 - k S_I - (epsilon + D/b0) sat(S_I / phi).
// Derivation: for the model y''' + a2 y'' + a1 y' + a0 y = b0 u + d, S_I' = e''' + c1 e'' + c0 e'
// + ci e, and e''' = -a2 y'' - a1 y' - a0 y + b0 u + d - y_d'''; S_I' = 0 at d = 0 gives the
// equivalent control of eq. (4) (controller.hpp) less ci e / b0, so again S_I' = b0 (u - u_eq) + d.
// Why: inside the layer the boundary law settles where its restoring term balances the
// disturbance, S = d / (b0 (k + (epsilon + D/b0) / phi)), which for a constant d leaves the error
// e = S / c0 for good; here S_I settles there instead, while e obeys the derivative of S_I =
// const, e''' + c1 e'' + c0 e' + ci e = 0, and goes to 0. That needs s^3 + c1 s^2 + c0 s + ci
// Hurwitz: c0, c1, ci > 0 and c1 c0 > ci (Routh); ci = 0 is the boundary law exactly.
// ci in 1/s^3. I is summed by the rectangle rule over the control period, and, as the PID's
// integral (pid.hpp), stops while the command is beyond the actuator limit in the direction the
// error pushes it (an error e > 0 drives u down).
#pragma once

#include <limits>

#include "fsmc/core/controller.hpp"
#include "fsmc/core/sliding_mode.hpp"  // saturate_unit

namespace fsmc {

struct IntegralSmcGains {
  SlidingSurface surface;
  //! The integral's weight, 1/s^3: with the paper's c0 = 1e4, c1 = 200 the sliding dynamics'
  //! roots are about -20 rad/s (the integral's) and a pair near -90 rad/s.
  double ci = 2e5;
  double k = 0.2;                     //!< V per rad/s^2
  double epsilon = 0.1;               //!< V
  double disturbance_bound = 3000.0;  //!< D, rad/s^3
  double phi = 5.0;                   //!< layer half-width, rad/s^2
};

void validate(const IntegralSmcGains& gains, const std::string& field = "integral");

class IntegralSmc final : public Controller {
public:
  //! sample_time_s: the period I is summed over; u_max: the limit its summing stops at.
  IntegralSmc(ThirdOrderPlant model, IntegralSmcGains gains, double sample_time_s,
              double u_max = std::numeric_limits<double>::infinity());
  [[nodiscard]] ControlOutput compute(const ControlInput& input) noexcept override;
  void reset() noexcept override { integral_ = 0.0; }
  [[nodiscard]] std::unique_ptr<Controller> clone() const override;
  [[nodiscard]] std::string_view name() const noexcept override { return "integral"; }
  [[nodiscard]] const IntegralSmcGains& gains() const noexcept { return gains_; }

private:
  ThirdOrderPlant model_;
  IntegralSmcGains gains_;
  double sample_time_s_;
  double u_max_;
  double integral_ = 0.0;  //!< I up to the current sample, rad s
};

//! Inline, as every law's (sliding_mode.hpp).
inline ControlOutput IntegralSmc::compute(const ControlInput& input) noexcept {
  const TrackingError e = tracking_error(input);
  const double s = gains_.surface(e) + gains_.ci * integral_;
  const double switching = gains_.epsilon + gains_.disturbance_bound / model_.b0;
  const double u = equivalent_control(model_, gains_.surface, input) - gains_.ci * e.position / model_.b0 -
                   gains_.k * s - switching * saturate_unit(s / gains_.phi);
  const bool saturated_low = u <= -u_max_ && e.position > 0.0;
  const bool saturated_high = u >= u_max_ && e.position < 0.0;
  if (!saturated_low && !saturated_high) integral_ += e.position * sample_time_s_;
  return {.u = u, .surface = s};
}

}  // namespace fsmc
