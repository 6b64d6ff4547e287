// The paper's "diagonal" fuzzy controller: the one-input Mamdani map that replaces the switching
// term of the sliding-mode law, u_fuzz = -K_fuzz(S) sign(S) (paper eq. 5, used in eq. 6).
//
// Input S and output U are normalised to [-3, 3] (the caller scales S in and U out). Seven terms
// each (Figs. 4-5): SMB, SMM, SMS, SZ, SPS, SPM, SPB and UMB, UMM, UMS, UZ, UPS, UPM, UPB, with
// the anti-diagonal rule table IF S = SMB THEN U = UPB ... IF S = SPB THEN U = UMB, defuzzified
// by the centre of gravity. The resulting map is odd, zero at zero, non-increasing and bounded
// (|U| <= 2 + c_2/3 < 3, i.e. 8/3 for evenly spaced terms): conditions c and d under eq. 5.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include "fsmc/core/fuzzy_rule_base.hpp"

namespace fsmc::fuzzy {

//! Centres \f$ c_k = 3\,\mathrm{sign}(k)\,(|k|/3)^{\alpha} \f$, k = -3..3 (index k + 3).
//! alpha = 1 spaces them evenly; alpha > 1 packs them near 0 (finer control near S = 0),
//! alpha < 1 spreads them out. Throws InputError unless alpha is finite and > 0 and the seven
//! centres come out strictly increasing (a huge alpha underflows the inner ones to 0).
[[nodiscard]] std::array<double, 7> diagonal_term_centres(double spread_alpha = 1.0,
                                                         const std::string& field = "spread_alpha");

//! Seven terms SMB, SMM, SMS, SZ, SPS, SPM, SPB on [-3, 3] (output UMB ... UPB), triangles
//! centred at 3 sign(k) (|k|/3)^spread_alpha for k = -3..3 (alpha = 1: centres -3..3, neighbours
//! cross at 0.5), each triangle's feet at its neighbours' centres, left/right shoulders at the two
//! ends (cut at the universe); rules SMB->UPB, SMM->UPM, SMS->UPS, SZ->UZ, SPS->UMS, SPM->UMM,
//! SPB->UMB.
//! The end terms are true shoulders (SMB = left_shoulder(-3, c_-2), 1 for every S <= -3); inside
//! the universe they coincide with a shoulder cut there. Variables are named "S" and "U".
//! Throws InputError as diagonal_term_centres() does.
[[nodiscard]] MamdaniRuleBase diagonal_rule_base(double spread_alpha = 1.0);

//! The same map as diagonal_rule_base(spread_alpha).evaluate(), in closed form: for S between
//! two neighbouring centres exactly two rules fire, with strengths 1 - t and t, and the centroid
//! of their two clipped consequents is a ratio of polynomials in t (fuzzy_diagonal.cpp). Agrees
//! with the generic exact centroid to ~1e-15; exactly odd; a few nanoseconds, no branches the
//! caller pays for beyond finding the segment. Immutable, so threads may share one.
class DiagonalMap {
public:
  //! Throws InputError as diagonal_term_centres() does.
  explicit DiagonalMap(double spread_alpha = 1.0);

  //! U(S) on [-3, 3] for S clamped to [-3, 3]; 0 for a NaN S (the rule base's default output).
  //! Allocation-free. Inline: the fuzzy SMC's loop calls it every sample on its critical path.
  [[nodiscard]] double evaluate(double s) const noexcept {
    if (std::isnan(s)) return 0.0;  // nothing fires: the rule base's default output
    const double x = std::min(std::abs(s), 3.0);  // the paper's normalised universe [-3, 3]
    // Branch-free choice of the segment: S moves little from one sample to the next, but a sweep
    // or a chattering S would mispredict a branch at every centre.
    const Segment& g = segments_[static_cast<std::size_t>(x >= c4_) + static_cast<std::size_t>(x >= c5_)];
    const double t = (x - g.p) * g.inv_width;
    const double area = g.area[0] + t * (g.area[1] + t * g.area[2]);
    const double moment = g.moment[0] + t * (g.moment[1] + t * (g.moment[2] + t * g.moment[3]));
    // U = -G for S >= 0 and, the map being odd, +G for S < 0.
    return std::copysign(g.p + moment / area, -s);
  }

  [[nodiscard]] double spread_alpha() const noexcept { return spread_alpha_; }

  //! One segment [p, q] = [c_k, c_k+1], k = 3, 4, 5 (S >= 0): the area A(t) and the moment
  //! M(t) about p of the aggregated set as polynomials in t = (S - p) / (q - p).
  struct Segment {
    double p;
    double inv_width;                      //!< 1 / (q - p)
    std::array<double, 3> area;            //!< A(t) = area[0] + area[1] t + area[2] t^2
    std::array<double, 4> moment;          //!< M(t) = moment[0] + ... + moment[3] t^3
  };
  //! The closed form's coefficients, for code that evaluates it elsewhere (the C export):
  //! U(S) = -sign(S) (p + M(t) / A(t)) on the segment of x = min(|S|, 3), segment 0 below c4(),
  //! 1 below c5(), 2 from there.
  [[nodiscard]] const std::array<Segment, 3>& segments() const noexcept { return segments_; }
  [[nodiscard]] double c4() const noexcept { return c4_; }
  [[nodiscard]] double c5() const noexcept { return c5_; }

private:
  double spread_alpha_;
  double c4_;  //!< where segment 4 starts
  double c5_;  //!< where segment 5 starts
  std::array<Segment, 3> segments_;
};

}  // namespace fsmc::fuzzy
