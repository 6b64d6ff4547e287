#include "fsmc/core/fuzzy_diagonal.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"

namespace fsmc::fuzzy {
namespace {

constexpr double half_width = 3.0;  // the paper's normalised universe [-3, 3]

// Triangles between neighbouring centres and shoulders at the ends: a Ruspini partition, so at
// most two neighbouring terms fire and their memberships add up to 1.
LinguisticVariable seven_terms(std::string name, std::vector<std::string> term_names,
                               const std::array<double, 7>& c) {
  std::vector<Trapezoid> terms;
  terms.reserve(c.size());
  terms.push_back(left_shoulder(c[0], c[1]));
  for (std::size_t i = 1; i + 1 < c.size(); ++i)
    terms.push_back(triangle(c[i - 1], c[i], c[i + 1]));
  terms.push_back(right_shoulder(c[c.size() - 2], c[c.size() - 1]));
  return {.name = std::move(name),
          .universe = {.min = -half_width, .max = half_width},
          .term_names = std::move(term_names),
          .terms = std::move(terms)};
}

}  // namespace

std::array<double, 7> diagonal_term_centres(double spread_alpha) {
  if (!(std::isfinite(spread_alpha) && spread_alpha > 0.0))
    throw InputError("diagonal_rule_base: spread_alpha expected finite and > 0, got " +
                     format_number(spread_alpha));
  std::array<double, 7> centres{};
  for (int k = 1; k <= 3; ++k) {
    // Computed once for |k| and mirrored, so that the terms, and hence the map, are exactly odd;
    // alpha = 1 gives the integers exactly (the paper's figures), not 3 * (k / 3) rounded.
    const double c =
        spread_alpha == 1.0 ? static_cast<double>(k) : half_width * std::pow(k / 3.0, spread_alpha);
    centres[static_cast<std::size_t>(3 + k)] = c;
    centres[static_cast<std::size_t>(3 - k)] = -c;
  }
  for (std::size_t i = 0; i + 1 < centres.size(); ++i)
    if (!(centres[i] < centres[i + 1]))
      throw InputError("diagonal_rule_base: spread_alpha = " + format_number(spread_alpha) +
                       " makes neighbouring term centres coincide, expected a smaller value");
  return centres;
}

MamdaniRuleBase diagonal_rule_base(double spread_alpha) {
  const std::array<double, 7> centres = diagonal_term_centres(spread_alpha);
  LinguisticVariable s =
      seven_terms("S", {"SMB", "SMM", "SMS", "SZ", "SPS", "SPM", "SPB"}, centres);
  LinguisticVariable u =
      seven_terms("U", {"UMB", "UMM", "UMS", "UZ", "UPS", "UPM", "UPB"}, centres);
  // The anti-diagonal of the paper's table: S term i -> U term 6 - i (SMB -> UPB, ..., SPB -> UMB).
  std::vector<Rule> rules;
  rules.reserve(centres.size());
  for (std::size_t i = 0; i < centres.size(); ++i)
    rules.push_back({.input_term = i, .output_term = centres.size() - 1 - i});
  return MamdaniRuleBase(std::move(s), std::move(u), std::move(rules));
}

}  // namespace fsmc::fuzzy
