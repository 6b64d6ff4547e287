// What the study concludes across runs, at equal footing: the Monte Carlo spread of every
// controller, and the comparison of the laws at matched chattering on their held-out fronts.
//
// Matched chattering: each law's Pareto points (tuned on the model) judged on the truth give a
// front of iae against chattering. Between two of its points the front is interpolated linearly in
// log-log (both measures span decades); its range is widened by 10 % each way, because on the
// truth the smooth laws' points crowd at the chattering the disturbance itself imposes. The levels
// compared are the chattering of every law's points. And by Pareto dominance: a point dominates
// another when it is no worse on both measures and better on one.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fsmc/study/study.hpp"

namespace fsmc::study {

//! Median and 95th percentile of one measure over the truths that ran to the end.
struct Spread {
  double median = 0.0;
  double p95 = 0.0;
};

struct MonteCarloSpread {
  std::string controller;
  std::size_t truths = 0;
  std::size_t diverged = 0;
  Spread max_error_rad;  //!< max |e| over the legs
  Spread chattering_v_s;
  Spread peak_u_v;
};

//! Linear-interpolation percentile (q in [0, 1]) of finite values; NaN when there is none.
[[nodiscard]] double percentile(std::vector<double> values, double q);

[[nodiscard]] std::vector<MonteCarloSpread> monte_carlo_spreads(const StudyResult& result);

//! A law's held-out front, sorted by chattering, diverged points left out.
struct HeldOutFront {
  std::string controller;
  std::vector<double> chattering;  //!< V/s, ascending
  std::vector<double> iae;         //!< rad s
};
[[nodiscard]] HeldOutFront held_out_front(const ControllerStudy& controller);

//! iae of the front at chattering c (log-log interpolation), empty outside its range.
[[nodiscard]] std::optional<double> iae_at(const HeldOutFront& front, double chattering);

struct MatchedLevel {
  double chattering = 0.0;                                  //!< V/s
  std::vector<std::pair<std::string, double>> iae;          //!< per law that reaches this level
};

struct MatchedComparison {
  std::vector<MatchedLevel> levels;  //!< the chattering of every law's points, ascending
  //! Levels (V/s) inside both fronts where fuzzy's iae is below the boundary layer's.
  std::vector<double> fuzzy_better_than_boundary;
  std::size_t shared_levels = 0;  //!< levels inside both fuzzy's and boundary's fronts
  //! Boundary-layer points that some fuzzy point dominates, and fuzzy points some boundary point
  //! dominates, out of each front's points.
  std::size_t boundary_points_dominated_by_fuzzy = 0;
  std::size_t fuzzy_points_dominated_by_boundary = 0;
  std::size_t boundary_points = 0;
  std::size_t fuzzy_points = 0;
};

[[nodiscard]] MatchedComparison matched_comparison(const StudyResult& result);

}  // namespace fsmc::study
