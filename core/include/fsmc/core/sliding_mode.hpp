// The sliding-mode laws of the paper and the boundary-layer variant engineers use against chattering.
//
// All three share the equivalent control of eq. (4) computed on the controller's *model* of the
// plant (which may differ from the simulated plant) and differ in the reaching part:
//   classic  (eq. 4): u = u_eq - K S - (epsilon + D/b0) sgn(S)
//   boundary        : u = u_eq - K S - (epsilon + D/b0) sat(S/phi)
//   fuzzy    (eq. 6): u = u_eq - K S + output_scale * flc(input_scale * S)
// With the model exact, dS/dt = -b0 K S - (b0 epsilon + D) sgn(S) + d(t), so S S' < 0 whenever |d| < D:
// the reaching condition of eq. (3). K is in V/(rad/s^2), epsilon in V, D in rad/s^3 (units of d),
// phi in rad/s^2, input_scale in 1/(rad/s^2), output_scale in V.
#pragma once

#include "fsmc/core/controller.hpp"
#include "fsmc/core/fuzzy_diagonal.hpp"

namespace fsmc {

struct ClassicSmcGains {
  SlidingSurface surface;
  double k = 0.2;                    //!< linear reaching gain K, V per rad/s^2
  double epsilon = 0.1;              //!< switching margin, V
  double disturbance_bound = 3000.0; //!< D, the bound the designer assumes on |d|, rad/s^3
};

struct BoundaryLayerSmcGains {
  SlidingSurface surface;
  double k = 0.2;
  double epsilon = 0.1;
  double disturbance_bound = 3000.0;
  double phi = 5.0;  //!< layer half-width, rad/s^2: sgn(S) becomes S/phi inside |S| < phi
};

struct FuzzySmcGains {
  SlidingSurface surface;
  double k = 0.0;              //!< optional linear term -K S (the paper has none in eq. 6)
  double input_scale = 0.6;    //!< maps S (rad/s^2) onto the universe [-3, 3]
  double output_scale = 0.4;   //!< V per unit of the output universe
  double spread_alpha = 1.0;   //!< membership spread: centres at 3 sgn(k) (|k|/3)^alpha
};

void validate(const ClassicSmcGains& gains, const std::string& field = "classic");
void validate(const BoundaryLayerSmcGains& gains, const std::string& field = "boundary");
void validate(const FuzzySmcGains& gains, const std::string& field = "fuzzy");

class ClassicSmc final : public Controller {
public:
  ClassicSmc(ThirdOrderPlant model, ClassicSmcGains gains);  // validates
  [[nodiscard]] ControlOutput compute(const ControlInput& input) noexcept override;
  [[nodiscard]] std::unique_ptr<Controller> clone() const override;
  [[nodiscard]] std::string_view name() const noexcept override { return "classic"; }
  [[nodiscard]] const ClassicSmcGains& gains() const noexcept { return gains_; }

private:
  ThirdOrderPlant model_;
  ClassicSmcGains gains_;
};

class BoundaryLayerSmc final : public Controller {
public:
  BoundaryLayerSmc(ThirdOrderPlant model, BoundaryLayerSmcGains gains);
  [[nodiscard]] ControlOutput compute(const ControlInput& input) noexcept override;
  [[nodiscard]] std::unique_ptr<Controller> clone() const override;
  [[nodiscard]] std::string_view name() const noexcept override { return "boundary"; }
  [[nodiscard]] const BoundaryLayerSmcGains& gains() const noexcept { return gains_; }

private:
  ThirdOrderPlant model_;
  BoundaryLayerSmcGains gains_;
};

class FuzzySmc final : public Controller {
public:
  FuzzySmc(ThirdOrderPlant model, FuzzySmcGains gains);  // builds the diagonal rule base
  //! Inline, so that the leg loop, which knows the law's class, compiles it into its sample.
  [[nodiscard]] ControlOutput compute(const ControlInput& input) noexcept override {
    const double s = gains_.surface(tracking_error(input));
    // eq. (6), with the optional linear term of eq. (4) kept available
    return {.u = equivalent_control(model_, gains_.surface, input) - gains_.k * s + fuzzy_term(s), .surface = s};
  }
  [[nodiscard]] std::unique_ptr<Controller> clone() const override;
  [[nodiscard]] std::string_view name() const noexcept override { return "fuzzy"; }
  [[nodiscard]] const FuzzySmcGains& gains() const noexcept { return gains_; }
  //! The fuzzy reaching term alone, output_scale * flc(input_scale * S) (V), for plots and tests.
  [[nodiscard]] double fuzzy_term(double surface) const noexcept {
    return gains_.output_scale * flc_.evaluate(gains_.input_scale * surface);
  }

private:
  ThirdOrderPlant model_;
  FuzzySmcGains gains_;
  fuzzy::DiagonalMap flc_;  // the diagonal rule base in closed form
};

//! sgn with sgn(0) = 0, as in the paper's switching term.
[[nodiscard]] constexpr double sign(double x) noexcept { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

//! The boundary layer's saturation: x clipped to [-1, 1].
[[nodiscard]] constexpr double saturate_unit(double x) noexcept { return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x); }

// Every law's compute() is inline, so that the leg loop, which knows the law's class, compiles it
// into its sample (and interleaves batched legs through it) instead of calling it.

inline ControlOutput ClassicSmc::compute(const ControlInput& input) noexcept {
  const double s = gains_.surface(tracking_error(input));
  const double switching = gains_.epsilon + gains_.disturbance_bound / model_.b0;
  // eq. (4)
  return {.u = equivalent_control(model_, gains_.surface, input) - gains_.k * s - switching * sign(s),
          .surface = s};
}

inline ControlOutput BoundaryLayerSmc::compute(const ControlInput& input) noexcept {
  const double s = gains_.surface(tracking_error(input));
  const double switching = gains_.epsilon + gains_.disturbance_bound / model_.b0;
  return {.u = equivalent_control(model_, gains_.surface, input) - gains_.k * s -
               switching * saturate_unit(s / gains_.phi),
          .surface = s};
}

}  // namespace fsmc
