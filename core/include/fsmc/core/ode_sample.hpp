// One control sample of a nonlinear truth: x' = f(x, tau) integrated over tau in [0, h) by
// Boost.Odeint's error-controlled Dormand-Prince 5(4) (runge_kutta_dopri5 under make_controlled,
// driven by integrate_adaptive), on a std::array state so that nothing is allocated.
//
// The inputs held over the sample (SampleInput: u, the quadratic disturbance and at most one step
// each) make f smooth in tau except at the steps. The interval is split there, [0, tau_1),
// [tau_1, tau_2), ..., [tau_m, h), and each piece is integrated by a fresh stepper: dopri5 reuses
// its last stage as the next first one (FSAL), so carrying it across a jump of f would start the
// next piece with the derivative before the step. On a piece, a step counts iff it happened at or
// before the piece's start (disturbance_on_piece), so the stages at the piece's right end, which
// dopri5 does evaluate (c = 1), still see the left limit.
//
// Every truth that integrates a nonlinear ODE does it through integrate_sample(); none by hand.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include "fsmc/core/option_fields.hpp"
#include "fsmc/core/sample_input.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc {

//! Odeint's step control: a step is accepted when, for every component,
//! \f$ |err_i| \le \epsilon_{abs} + \epsilon_{rel} (|x_i| + \Delta t\, |\dot x_i|) \f$.
//! With the defaults the global error stays ~0.2 epsilon_rel of the signal's peak over a whole
//! run: 2e-10 for the motor truth against the exact discretisation of the reduced plant over
//! 11 500 samples of a PRBS (test_servo_motor.cpp). (The mechanism truth integrates with looser
//! tolerances of its own, MechanismTruth::integration, which say why.) Ten times tighter costs
//! about 1.5 times as much (bench_truth.cpp times the truths). Where the right-hand side has a kink
//! (an amplifier entering or leaving its voltage limit) the embedded error estimate under-reads
//! it: there the error reaches ~4e-8 of the state (test_servo_motor.cpp), then decays.
struct OdeSampleOptions {
  //! Floor of the tolerance, in the state's own units (rad, rad/s, A, m, J): what "zero" means
  //! for a component passing through zero. Lower it only for states far below 1e-3 in size.
  double absolute_tolerance = 1e-12;
  //! Local error per step relative to the component's size.
  double relative_tolerance = 1e-9;
  //! The first trial step of each piece, as a fraction of the piece's length, in (0, 1]; the
  //! controller then adapts it. Near the step the tolerance settles on, it saves rejected steps.
  double first_step_fraction = 0.15;
};

//! OdeSampleOptions described once (option_fields.hpp): the rule of each tolerance.
inline constexpr std::array<OptionField<OdeSampleOptions>, 3> ode_sample_option_fields{{
    {"absolute_tolerance", "", "", OptionRule::positive, "floor of the tolerance, in the state's own units",
     &OdeSampleOptions::absolute_tolerance},
    {"relative_tolerance", "", "", OptionRule::positive, "local error per step relative to the component's size",
     &OdeSampleOptions::relative_tolerance},
    {"first_step_fraction", "", "", OptionRule::step_fraction, "first trial step, as a fraction of the piece",
     &OdeSampleOptions::first_step_fraction},
}};

//! Throws InputError naming `field`.<member> for the first field that breaks its rule.
inline void validate(const OdeSampleOptions& options, const std::string& field = "integration") {
  validate_options(options, ode_sample_option_fields, FieldNames::member, field);
}

//! The disturbance of `input` at tau on the piece of the sample that starts at piece_start: the
//! quadratic plus the step iff the step lies in (0, piece_start]. Use it, not disturbance_at(),
//! inside a system integrated by integrate_sample().
[[nodiscard]] constexpr double disturbance_on_piece(const SampleInput& input, double tau, double h,
                                                    double piece_start) noexcept {
  const bool stepped = input.step_offset_s > 0.0 && input.step_offset_s <= piece_start;
  return input.smooth_at(tau, h) + (stepped ? input.step_size : 0.0);
}

//! Integrates x over [0, h) from x(0) = x to x(h) = x (in place), split at the inner steps of
//! `inputs` in (0, h) (equal offsets split once). `system(x, dxdt, tau, piece_start)` writes
//! x'(tau) into dxdt; it evaluates the inputs with disturbance_on_piece(input, tau, h,
//! piece_start). Returns the number of accepted steps. Allocation-free when `system` is.
//! Throws what `system` throws, and odeint's step_adjustment_error when the step control fails
//! 500 times in a row; checking x for finiteness is the caller's job (a NaN passes the control).
template <std::size_t N, std::size_t M, class System>
std::size_t integrate_sample(System& system, std::array<double, N>& x, const std::array<SampleInput, M>& inputs,
                             double h, const OdeSampleOptions& options = {}) {
  namespace odeint = boost::numeric::odeint;
  using State = std::array<double, N>;

  // Break points 0 < tau_1 < ... < tau_m < h, by insertion (M is 1 or 3).
  std::array<double, M + 2> bounds{};
  std::size_t count = 1;  // bounds[0] = 0
  for (const SampleInput& input : inputs) {
    const double tau = input.step_offset_s;
    if (!(tau > 0.0 && tau < h)) continue;
    std::size_t k = count;
    while (k > 1 && bounds[k - 1] > tau) --k;
    if (bounds[k - 1] == tau) continue;  // the same instant as another leg's step
    for (std::size_t j = count; j > k; --j) bounds[j] = bounds[j - 1];
    bounds[k] = tau;
    ++count;
  }
  bounds[count] = h;

  std::size_t steps = 0;
  for (std::size_t piece = 0; piece < count; ++piece) {
    const double start = bounds[piece];
    const double end = bounds[piece + 1];
    auto rhs = [&system, start](const State& s, State& ds, double tau) { system(s, ds, tau, start); };
    // A fresh controlled stepper per piece: no FSAL derivative carried across a step.
    auto stepper = odeint::make_controlled(options.absolute_tolerance, options.relative_tolerance,
                                           odeint::runge_kutta_dopri5<State>());
    steps += odeint::integrate_adaptive(stepper, rhs, x, start, end, options.first_step_fraction * (end - start));
  }
  return steps;
}

//! integrate_sample() for a system driven by one SampleInput.
template <std::size_t N, class System>
std::size_t integrate_sample(System& system, std::array<double, N>& x, const SampleInput& input, double h,
                             const OdeSampleOptions& options = {}) {
  return integrate_sample(system, x, std::array<SampleInput, 1>{input}, h, options);
}

}  // namespace fsmc
