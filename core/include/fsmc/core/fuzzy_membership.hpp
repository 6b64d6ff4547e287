// Fuzzy membership functions and linguistic variables (the paper's Figs. 4 and 5).
//
// Every term the toolkit needs is piecewise linear, so one shape covers them all: a trapezoid
// (a, b, c, d) that is 0 below a, rises linearly to 1 on [a, b], stays 1 on [b, c] and falls
// linearly to 0 on [c, d]. A triangle has b == c; a left shoulder has a = b = -inf; a right
// shoulder has c = d = +inf; a == b or c == d is a vertical edge. Keeping a single plain shape
// (no virtual terms) is what lets the rule base compute the centroid exactly and without heap use.
//
// A linguistic variable is a named universe of discourse [min, max] (the paper normalises S and U
// to [-3, 3]) with named terms. Units are those of the variable (normalised, dimensionless here).
#pragma once

#include <string>
#include <vector>

namespace fsmc::fuzzy {

//! Piecewise-linear membership: 0 below a, rises to 1 on [a,b], 1 on [b,c], falls to 0 on [c,d].
//! a, b may be -infinity (left shoulder: 1 for all x <= c); c, d may be +infinity (right shoulder).
//! a == b (or c == d) is a vertical edge, used for a shoulder cut at the universe's end.
//! The default {0, 0, 0, 0} is a zero-width spike, which validation rejects.
struct Trapezoid {
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;
  double d = 0.0;

  //! \f$ \mu(x) \f$ in [0, 1]; 1 exactly on [b, c] (so the point of a vertical edge is
  //! inside the set); 0 for NaN.
  [[nodiscard]] double operator()(double x) const noexcept {
    // Defined here because the rule base calls it per rule per step. Ordered so that a vertical
    // edge never divides by zero; NaN fails every comparison and lands on 0.
    if (x < b) return x > a ? (x - a) / (b - a) : 0.0;
    if (x <= c) return 1.0;
    return x < d ? (d - x) / (d - c) : 0.0;
  }
};

//! Triangle with feet at left_foot and right_foot and \f$ \mu = 1 \f$ at peak.
//! Throws InputError unless left_foot <= peak <= right_foot, all finite, left_foot < right_foot.
[[nodiscard]] Trapezoid triangle(double left_foot, double peak, double right_foot);

//! Left shoulder: \f$ \mu = 1 \f$ for x <= flat_until, falling linearly to 0 at zero_at.
//! Throws InputError unless both are finite and flat_until <= zero_at (equal: vertical edge).
[[nodiscard]] Trapezoid left_shoulder(double flat_until, double zero_at);

//! Right shoulder: 0 up to zero_at, rising linearly to 1 at flat_from, 1 for x >= flat_from.
//! Throws InputError unless both are finite and zero_at <= flat_from (equal: vertical edge).
[[nodiscard]] Trapezoid right_shoulder(double zero_at, double flat_from);

//! The trapezoid as "{a, b, c, d}" with shortest round-trip numbers, so a failing case can be
//! reproduced from a message.
[[nodiscard]] std::string to_string(const Trapezoid& t);

//! Universe of discourse [min, max] of a linguistic variable.
struct Universe {
  double min = -3.0;
  double max = 3.0;
};

//! A named variable with named terms; term_names[i] names terms[i].
struct LinguisticVariable {
  std::string name;
  Universe universe;
  std::vector<std::string> term_names;
  std::vector<Trapezoid> terms;
};

//! Throws InputError naming the variable (and the term) unless: the name is non-empty; the
//! universe is finite with min < max; there is at least one term and as many names as terms;
//! names are non-empty and distinct; each term has a <= b <= c <= d, a < d, no NaN, infinite
//! ends only as shoulders (a = -inf needs b = -inf, d = +inf needs c = +inf); and each term's
//! support (a, d) overlaps the universe over a positive length (else it could never matter).
void validate(const LinguisticVariable& variable);

}  // namespace fsmc::fuzzy
