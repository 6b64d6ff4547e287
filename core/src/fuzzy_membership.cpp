#include "fsmc/core/fuzzy_membership.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <string_view>
#include <system_error>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"

namespace fsmc::fuzzy {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// Empty when the shape is admissible, else what is wrong with it.
std::string shape_problem(const Trapezoid& t) {
  for (const double v : {t.a, t.b, t.c, t.d})
    if (std::isnan(v)) return "expected no NaN";
  if (!(t.a <= t.b && t.b <= t.c && t.c <= t.d)) return "expected a <= b <= c <= d";
  if (!(t.a < t.d)) return "expected a < d (a set of zero width)";
  if (t.b == infinity || t.c == -infinity) return "expected b < +inf and c > -inf";
  if (t.a == -infinity && t.b != -infinity)
    return "expected b = -inf when a = -inf (a left shoulder)";
  if (t.d == infinity && t.c != infinity)
    return "expected c = +inf when d = +inf (a right shoulder)";
  return {};
}

[[noreturn]] void fail(std::string_view variable, std::string_view what) {
  throw InputError("linguistic variable '" + std::string(variable) + "': " + std::string(what));
}

}  // namespace

Trapezoid triangle(double left_foot, double peak, double right_foot) {
  if (!(std::isfinite(left_foot) && std::isfinite(peak) && std::isfinite(right_foot) &&
        left_foot <= peak && peak <= right_foot && left_foot < right_foot))
    throw InputError(
        "triangle: expected finite left_foot <= peak <= right_foot with left_foot < "
        "right_foot, got " +
        to_string({.a = left_foot, .b = peak, .c = peak, .d = right_foot}));
  return {.a = left_foot, .b = peak, .c = peak, .d = right_foot};
}

Trapezoid left_shoulder(double flat_until, double zero_at) {
  if (!(std::isfinite(flat_until) && std::isfinite(zero_at) && flat_until <= zero_at))
    throw InputError("left_shoulder: expected finite flat_until <= zero_at, got (" +
                     format_number(flat_until) + ", " + format_number(zero_at) + ")");
  return {.a = -infinity, .b = -infinity, .c = flat_until, .d = zero_at};
}

Trapezoid right_shoulder(double zero_at, double flat_from) {
  if (!(std::isfinite(zero_at) && std::isfinite(flat_from) && zero_at <= flat_from))
    throw InputError("right_shoulder: expected finite zero_at <= flat_from, got (" +
                     format_number(zero_at) + ", " + format_number(flat_from) + ")");
  return {.a = zero_at, .b = flat_from, .c = infinity, .d = infinity};
}

std::string to_string(const Trapezoid& t) {
  // Appended piecewise: GCC 12 -O2 warns falsely (-Wrestrict) on "{" + std::string&&.
  std::string text = "{";
  for (const double v : {t.a, t.b, t.c}) text.append(format_number(v)).append(", ");
  return text.append(format_number(t.d)).append("}");
}

void validate(const LinguisticVariable& variable) {
  const std::string_view name = variable.name;
  if (name.empty()) throw InputError("linguistic variable: expected a non-empty name");

  const Universe& u = variable.universe;
  if (!(std::isfinite(u.min) && std::isfinite(u.max) && u.min < u.max))
    fail(name, "universe expected finite min < max, got [" + format_number(u.min) + ", " +
                   format_number(u.max) + "]");

  if (variable.terms.empty()) fail(name, "expected at least one term");
  if (variable.term_names.size() != variable.terms.size())
    fail(name, "expected one name per term, got " + std::to_string(variable.term_names.size()) +
                   " names for " + std::to_string(variable.terms.size()) + " terms");

  std::set<std::string_view> seen;
  for (std::size_t i = 0; i < variable.terms.size(); ++i) {
    const std::string& term = variable.term_names[i];
    if (term.empty()) fail(name, "term " + std::to_string(i) + " expected a non-empty name");
    if (!seen.insert(term).second) fail(name, "term name '" + term + "' appears twice");

    const Trapezoid& t = variable.terms[i];
    if (const std::string problem = shape_problem(t); !problem.empty())
      fail(name, "term '" + term + "' " + problem + ", got " + to_string(t));
    // A term living entirely outside the universe never fires (input) or adds no area (output).
    if (!(std::max(t.a, u.min) < std::min(t.d, u.max)))
      fail(name, "term '" + term + "' expected its support " + to_string(t) +
                     " to overlap the universe [" + format_number(u.min) + ", " +
                     format_number(u.max) + "]");
  }
}

}  // namespace fsmc::fuzzy
