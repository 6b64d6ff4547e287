// One-input Mamdani fuzzy system with an exact centroid (the paper's fuzzy controller, whose
// output "uses the gravity model approach", i.e. the centre of gravity).
//
// For a crisp input x (clamped to the input universe) rule r fires with strength
// \f$ w_r = \mu_{in(r)}(x) \f$; its consequent is clipped (min implication) to
// \f$ \min(w_r, \mu_{out(r)}(y)) \f$ and the clipped sets are joined by max (aggregation):
// \f$ f(y) = \max_r \min(w_r, \mu_{out(r)}(y)) \f$ on the output universe. The crisp output is
// the centroid \f$ \int y f(y)\,dy / \int f(y)\,dy \f$.
//
// Every term is piecewise linear, so f is too, and evaluate() integrates it in closed form rather
// than sampling it (fuzzylite and MATLAB sample at a fixed resolution, error ~ 1/resolution^2 for
// continuous sets at midpoints and ~ 1/resolution at a jump). evaluate_sampled() gives the sampled
// value for comparison with those tools. Units are those of the two variables.
#pragma once

#include <cstddef>
#include <vector>

#include "fsmc/core/fuzzy_membership.hpp"

namespace fsmc::fuzzy {

//! IF input IS input.terms[input_term] THEN output IS output.terms[output_term].
struct Rule {
  std::size_t input_term = 0;
  std::size_t output_term = 0;
};

//! One-input Mamdani system: min implication, max aggregation, centroid defuzzification.
//! Immutable once built: its const members keep no state, so threads may share one.
class MamdaniRuleBase {
public:
  //! Fixed capacity of each variable, so that evaluate() works in std::array scratch.
  static constexpr std::size_t max_terms = 16;

  //! Validates both variables (see validate()), that each has at most max_terms terms, that there
  //! is at least one rule and every rule's terms exist, and that default_output is finite;
  //! throws InputError naming the variable, term or rule otherwise.
  MamdaniRuleBase(LinguisticVariable input, LinguisticVariable output, std::vector<Rule> rules,
                  double default_output = 0.0);

  //! Crisp output: exact centroid of the aggregated piecewise-linear output set, input clamped to
  //! its universe. default_output when no rule fires (also for a NaN input); never NaN.
  //! Allocation-free.
  [[nodiscard]] double evaluate(double x) const noexcept;

  //! Same with the centroid sampled at `resolution` midpoints over the output universe (what
  //! fuzzylite/MATLAB do): \f$ \sum_i y_i f(y_i) / \sum_i f(y_i) \f$,
  //! \f$ y_i = min + (i + 1/2)(max - min)/resolution \f$. Throws InputError if resolution < 1.
  [[nodiscard]] double evaluate_sampled(double x, int resolution) const;

  [[nodiscard]] const LinguisticVariable& input() const noexcept { return input_; }
  [[nodiscard]] const LinguisticVariable& output() const noexcept { return output_; }
  [[nodiscard]] const std::vector<Rule>& rules() const noexcept { return rules_; }
  [[nodiscard]] double default_output() const noexcept { return default_output_; }

  //! The aggregated output membership \f$ f(y) \f$ at y for input x (for plots and tests);
  //! 0 outside the output universe.
  [[nodiscard]] double aggregated_membership(double x, double y) const noexcept;

private:
  LinguisticVariable input_;
  LinguisticVariable output_;
  std::vector<Rule> rules_;
  double default_output_;
};

}  // namespace fsmc::fuzzy
