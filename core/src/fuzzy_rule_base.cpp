#include "fsmc/core/fuzzy_rule_base.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"

namespace fsmc::fuzzy {
namespace {

constexpr std::size_t capacity = MamdaniRuleBase::max_terms;

// Scratch types below leave their arrays uninitialised on purpose: only the first `count`
// entries are ever read, and zero-filling them would be a good part of evaluate()'s cost.

// The output terms that fire for one input, with their strengths: with max aggregation, rules
// that share a consequent collapse into one clipped set at the largest of their strengths.
struct Firing {
  std::array<std::size_t, capacity> term;
  std::array<double, capacity> strength;
  std::size_t count = 0;
};

Firing fire(const LinguisticVariable& input, std::size_t output_terms,
            const std::vector<Rule>& rules, double x) noexcept {
  // A NaN input survives the clamp, every membership of it is 0, so nothing fires.
  const double clamped = std::clamp(x, input.universe.min, input.universe.max);
  std::array<double, capacity> per_term;
  std::fill_n(per_term.begin(), output_terms, 0.0);
  for (const Rule& rule : rules) {
    double& w = per_term[rule.output_term];
    w = std::max(w, input.terms[rule.input_term](clamped));
  }
  Firing firing;
  for (std::size_t k = 0; k < output_terms; ++k) {
    if (per_term[k] > 0.0) {
      firing.term[firing.count] = k;
      firing.strength[firing.count] = per_term[k];
      ++firing.count;
    }
  }
  return firing;
}

//! \f$ f(y) = \max_k \min(w_k, \mu_k(y)) \f$ for the firing terms.
double aggregate(const Firing& firing, const std::vector<Trapezoid>& terms, double y) noexcept {
  double f = 0.0;
  for (std::size_t i = 0; i < firing.count; ++i)
    f = std::max(f, std::min(firing.strength[i], terms[firing.term[i]](y)));
  return f;
}

//! A line \f$ L(y) = value + slope (y - y_0) \f$ referred to the left end y0 of its interval.
struct Line {
  double value;
  double slope;
  [[nodiscard]] double at(double y, double y0) const noexcept { return value + slope * (y - y0); }
};

// min(w, mu(y)) for one firing term: 0 up to a, rising to w at p, w up to q, falling to 0 at d.
struct ClippedSet {
  double a;
  double p;
  double q;
  double d;
  double w;
  double rise;  // slope 1 / (b - a) of the rising edge, when it has one
  double fall;  // slope 1 / (d - c) of the falling edge, when it has one

  // The line this set follows on an interval [y0, y1] free of its breakpoints (false where it
  // is 0). The piece is told by the interval's midpoint m against the breakpoints themselves,
  // so it agrees with the intervals, and a vertical edge at an end cannot leak the other side.
  bool line_on(double y0, double m, Line& line) const noexcept {
    if (!(m > a && m < d)) return false;
    if (m < p)
      line = {.value = (y0 - a) * rise, .slope = rise};
    else if (m > q)
      line = {.value = (d - y0) * fall, .slope = -fall};
    else
      line = {.value = w, .slope = 0.0};
    return true;
  }
};

ClippedSet clip(const Trapezoid& t, double w) noexcept {
  ClippedSet set{.a = t.a, .p = t.b, .q = t.c, .d = t.d, .w = w, .rise = 0.0, .fall = 0.0};
  // b > a excludes both a vertical edge and a shoulder (-inf - -inf would be NaN); at w = 1 the
  // corners stay b and c exactly (a + (b - a) need not round back to b).
  if (t.b > t.a) {
    set.rise = 1.0 / (t.b - t.a);
    if (w < 1.0) set.p = t.a + w * (t.b - t.a);
  }
  if (t.d > t.c) {
    set.fall = 1.0 / (t.d - t.c);
    if (w < 1.0) set.q = t.d - w * (t.d - t.c);
  }
  return set;
}

//! Running \f$ 2 \int f \f$ and \f$ 6 \int y f \f$ of a piecewise-linear f (the factors keep
//! divisions out of the loop; the centroid is their ratio times 1/3).
struct Integrals {
  double twice_area = 0.0;
  double six_moment = 0.0;

  //! Exact for f linear on [p, q]: \f$ \int f = h (f_p + f_q)/2 \f$,
  //! \f$ \int y f = h (p (2 f_p + f_q) + q (f_p + 2 f_q)) / 6 \f$, h = q - p.
  void add_linear(double p, double q, double fp, double fq) noexcept {
    const double h = q - p;
    twice_area += h * (fp + fq);
    six_moment += h * (p * (2.0 * fp + fq) + q * (fp + 2.0 * fq));
  }
};

// Integrates the upper envelope of the lines over [y0, y1]. The envelope of lines is convex, so
// walking from y0 the line on top only ever hands over to a steeper one: take the earliest
// crossing by a steeper line, integrate up to it, switch, repeat (at most count pieces).
void integrate_envelope(const std::array<Line, capacity>& lines, std::size_t count, double y0,
                        double y1, Integrals& integrals) noexcept {
  constexpr std::size_t none = capacity;
  std::size_t top = 0;
  for (std::size_t k = 1; k < count; ++k) {
    const bool higher = lines[k].value > lines[top].value;
    const bool as_high_but_steeper =
        lines[k].value == lines[top].value && lines[k].slope > lines[top].slope;
    if (higher || as_high_but_steeper) top = k;
  }
  double t = y0;
  while (true) {
    std::size_t next = none;
    double handover = y1;
    const double top_at_t = lines[top].at(t, y0);
    for (std::size_t k = 0; k < count; ++k) {
      const double climb = lines[k].slope - lines[top].slope;
      if (!(climb > 0.0)) continue;
      // Rounding may put a steeper line a hair above the top one: it takes over at once.
      const double gap = std::max(top_at_t - lines[k].at(t, y0), 0.0);
      const double crossing = t + gap / climb;
      const bool earlier = crossing < handover;
      const bool same_but_steeper =
          crossing == handover && next != none && lines[k].slope > lines[next].slope;
      if (earlier || same_but_steeper) {
        handover = crossing;
        next = k;
      }
    }
    integrals.add_linear(t, handover, top_at_t, lines[top].at(handover, y0));
    if (next == none) return;
    t = handover;
    top = next;
  }
}

}  // namespace

MamdaniRuleBase::MamdaniRuleBase(LinguisticVariable input, LinguisticVariable output,
                                 std::vector<Rule> rules, double default_output)
    : input_(std::move(input)),
      output_(std::move(output)),
      rules_(std::move(rules)),
      default_output_(default_output) {
  for (const LinguisticVariable* variable : {&input_, &output_}) {
    validate(*variable);
    if (variable->terms.size() > max_terms)
      throw InputError("linguistic variable '" + variable->name + "': expected at most " +
                       std::to_string(max_terms) + " terms, got " +
                       std::to_string(variable->terms.size()));
  }
  if (rules_.empty()) throw InputError("rules: expected at least one rule");
  for (std::size_t r = 0; r < rules_.size(); ++r) {
    const auto check = [r](std::size_t index, const LinguisticVariable& variable,
                           const char* field) {
      if (index >= variable.terms.size())
        throw InputError("rule " + std::to_string(r) + ": " + field + " " + std::to_string(index) +
                         " expected < " + std::to_string(variable.terms.size()) +
                         " (the terms of '" + variable.name + "')");
    };
    check(rules_[r].input_term, input_, "input_term");
    check(rules_[r].output_term, output_, "output_term");
  }
  if (!std::isfinite(default_output_))
    throw InputError("default_output: expected a finite number, got " +
                     format_number(default_output_));
}

double MamdaniRuleBase::evaluate(double x) const noexcept {
  const Firing firing = fire(input_, output_.terms.size(), rules_, x);
  if (firing.count == 0) return default_output_;

  // Breakpoints of every clipped set: its feet a, d and where its edges meet the clip level w
  // (b and c themselves when w = 1); infinite ones fall outside the universe.
  const double lo = output_.universe.min;
  const double hi = output_.universe.max;
  std::array<ClippedSet, capacity> sets;
  std::array<double, 4 * capacity + 2> points;
  std::size_t n = 0;
  points[n++] = lo;
  points[n++] = hi;
  for (std::size_t i = 0; i < firing.count; ++i) {
    const ClippedSet& set = sets[i] = clip(output_.terms[firing.term[i]], firing.strength[i]);
    for (const double y : {set.a, set.p, set.q, set.d})
      if (y > lo && y < hi) points[n++] = y;
  }
  std::sort(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(n));

  Integrals integrals;
  std::array<Line, capacity> lines;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const double y0 = points[j];
    const double y1 = points[j + 1];
    if (!(y1 > y0)) continue;
    const double middle = 0.5 * (y0 + y1);
    std::size_t count = 0;
    for (std::size_t i = 0; i < firing.count; ++i)
      if (sets[i].line_on(y0, middle, lines[count])) ++count;
    if (count == 1)
      integrals.add_linear(y0, y1, lines[0].value, lines[0].at(y1, y0));
    else if (count > 1)
      integrate_envelope(lines, count, y0, y1, integrals);
  }
  // A strength so small that the area underflows is as good as nothing firing.
  return integrals.twice_area > 0.0 ? integrals.six_moment / (3.0 * integrals.twice_area)
                                    : default_output_;
}

double MamdaniRuleBase::evaluate_sampled(double x, int resolution) const {
  if (resolution < 1)
    throw InputError("evaluate_sampled: resolution expected >= 1, got " +
                     std::to_string(resolution));
  const Firing firing = fire(input_, output_.terms.size(), rules_, x);
  if (firing.count == 0) return default_output_;
  const double lo = output_.universe.min;
  const double step = (output_.universe.max - lo) / resolution;
  double sum = 0.0;
  double weighted = 0.0;
  for (int i = 0; i < resolution; ++i) {
    const double y = lo + (i + 0.5) * step;
    const double f = aggregate(firing, output_.terms, y);
    sum += f;
    weighted += y * f;
  }
  return sum > 0.0 ? weighted / sum : default_output_;
}

double MamdaniRuleBase::aggregated_membership(double x, double y) const noexcept {
  if (!(y >= output_.universe.min && y <= output_.universe.max)) return 0.0;
  return aggregate(fire(input_, output_.terms.size(), rules_, x), output_.terms, y);
}

}  // namespace fsmc::fuzzy
