#include "fsmc/core/fuzzy_diagonal.hpp"

#include <algorithm>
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

std::array<double, 7> diagonal_term_centres(double spread_alpha, const std::string& field) {
  if (!(std::isfinite(spread_alpha) && spread_alpha > 0.0))
    throw InputError(field + ": expected a finite number > 0, got " + format_number(spread_alpha));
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
      throw InputError(field + ": " + format_number(spread_alpha) +
                       " makes neighbouring term centres coincide in double precision; expected a smaller value");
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

namespace fsmc::fuzzy {

// The closed form. For S in [p, q] = [c_k, c_k+1], k = 3..5, rules k and k + 1 fire with
// strengths 1 - t and t, t = (S - p) / h, h = q - p; by the mirror symmetry of the terms U(S) is
// minus the centroid G of output terms k (clipped at 1 - t) and k + 1 (clipped at t). With
// h_L = p - c_k-1 and h_R = c_k+2 - q (0 for k = 5, where term 6 is cut at the universe), and the
// moments taken about p, the aggregated set is three pieces:
//   [c_k-1, p]  term k's rising edge clipped at 1 - t:  A = h_L (1 - t^2) / 2,
//               M = -h_L^2 (1 - t^3) / 6;
//   [p, q]      max of the two complementary clipped edges, whose area is h / 2 for every t and
//               whose moment, though the envelope changes shape at t = 1/2, is one polynomial:
//               M = h^2 (1 + 3 t^2 - 2 t^3) / 6 (both shapes give it: g(t) + g(1 - t) = 1/2);
//   [q, c_k+2]  term k+1's falling edge clipped at t:  A = h_R t (2 - t) / 2,
//               M = h A + h_R^2 t (3 - 3 t + t^2) / 6;
// so G = p + M(t) / A(t), a cubic over a quadratic, with coefficients fixed per segment.
DiagonalMap::DiagonalMap(double spread_alpha) : spread_alpha_(spread_alpha) {
  const std::array<double, 7> c = diagonal_term_centres(spread_alpha);
  c4_ = c[4];
  c5_ = c[5];
  for (std::size_t k = 3; k <= 5; ++k) {
    const double h = c[k + 1] - c[k];
    const double l = c[k] - c[k - 1];
    const double r = k + 2 < c.size() ? c[k + 2] - c[k + 1] : 0.0;
    segments_[k - 3] = {
        .p = c[k],
        .inv_width = 1.0 / h,
        .area = {(l + h) / 2.0, r, -(l + r) / 2.0},
        // At k = 3, l = h exactly (the centres are mirrored), so moment[0] = 0 and U(0) = 0.
        .moment = {(h * h - l * l) / 6.0, h * r + r * r / 2.0, (h * h - h * r - r * r) / 2.0,
                   (l * l - 2.0 * h * h + r * r) / 6.0},
    };
  }
}

}  // namespace fsmc::fuzzy
