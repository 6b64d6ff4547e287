// The trade-off between tracking and chattering: tune_gains repeated with the chattering weight
// swept over a log grid (the error weight stays), each point warm-started from the previous
// point's best gains, all on one objective so that every point is measured against the same
// references E_ref, C_ref (those of the starting gains). Two fronts come out:
//   - the sweep's optima, each the best of its own weighting;
//   - the non-dominated set of every evaluation the sweep made (an evaluation is dominated when
//     another has no larger E / E_ref and no larger C / C_ref, and a smaller one of the two),
//     usually denser and never worse.
// Only evaluations that ran every case to the end and met every hard goal enter the fronts.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "fsmc/core/option_fields.hpp"
#include "fsmc/tuning/tuner.hpp"

namespace fsmc::tuning {

struct ParetoOptions {
  //! Grid points, >= 2, log-spaced from min to max chatter weight (both > 0, min < max).
  int points = 7;
  double min_chatter_weight = 1e-3;
  double max_chatter_weight = 10.0;
  //! Start each point from the previous point's best gains (the sweep runs from the largest
  //! weight down); false: every point from the original start.
  bool warm_start = true;
};

inline constexpr std::array<OptionField<ParetoOptions>, 4> pareto_option_fields{{
    {"points", "--pareto-points", "", OptionRule::at_least_one, "Points of the sweep (>= 2)", &ParetoOptions::points},
    {"min_chatter_weight", "", "", OptionRule::positive, "The sweep's lowest chatter weight",
     &ParetoOptions::min_chatter_weight},
    {"max_chatter_weight", "", "", OptionRule::positive, "The sweep's highest chatter weight",
     &ParetoOptions::max_chatter_weight},
    {"warm_start", "", "", OptionRule::any, "Start each point from the previous point's best",
     &ParetoOptions::warm_start},
}};

//! Throws InputError naming the option (its member, or its flag with FieldNames::flag) unless
//! the options keep their rules, points >= 2 and min < max.
void validate(const ParetoOptions& options, FieldNames names = FieldNames::member);

//! The log grid min * (max / min)^(i / (points - 1)), i = 0 .. points - 1.
[[nodiscard]] std::vector<double> chatter_weight_grid(const ParetoOptions& options);

struct ParetoPoint {
  double chatter_weight = 0.0;
  double error_weight = 0.0;
  double error_ratio = 0.0;    //!< E / E_ref of the point's best gains
  double chatter_ratio = 0.0;  //!< C / C_ref
  bool feasible = true;
  bool dominated = false;  //!< by another sweep point
  ControllerGains gains;
  std::vector<double> values;  //!< the parameters, table order
  int evaluations = 0;
  double time_s = 0.0;
  TerminationType termination = TerminationType::failure;
  Budget budget = Budget::none;
};

//! One evaluation on the all-evaluations front.
struct FrontPoint {
  double error_ratio = 0.0;
  double chatter_ratio = 0.0;
  double error = 0.0;       //!< the evaluation's aggregated E, whose ratio is error_ratio
  double chattering = 0.0;  //!< its aggregated C, V/s
  std::size_t sweep_point = 0;  //!< which sweep point's search made it
  int evaluation = 0;           //!< its index within that search
  std::vector<double> values;
};

struct ParetoResult {
  ControllerKind kind = ControllerKind::fuzzy;
  std::vector<std::string> parameter_names;
  double error_reference = 0.0;
  double chatter_reference = 0.0;
  double start_error_ratio = 1.0;  //!< where the starting gains sit (1, 1 on the first case)
  double start_chatter_ratio = 1.0;
  std::vector<ParetoPoint> points;  //!< in grid order (ascending chatter weight)
  std::vector<FrontPoint> front;    //!< sorted by error ratio
  //! Every usable evaluation's (error ratio, chatter ratio), for scatter plots.
  std::vector<std::array<double, 2>> all_points;
  int evaluations = 0;
  double time_s = 0.0;
  bool stopped = false;  //!< the stop flag ended the sweep early

  //! The sweep in a few lines: its size and time, then each point's weight and ratios.
  [[nodiscard]] std::string brief_report() const;
};

//! Indices of the non-dominated pairs (x, y), both minimised, in ascending x (ties: ascending y);
//! of equal pairs only the first is kept.
[[nodiscard]] std::vector<std::size_t> non_dominated(std::span<const std::array<double, 2>> points);

//! The sweep. options.search's budgets apply to each point; options.objective's chatter weight
//! is replaced by the grid's, its error weight must be > 0. Throws as tune_gains does. The stop
//! flag ends the sweep after the point it interrupts (that point keeps its best so far).
[[nodiscard]] ParetoResult pareto_front(ControllerKind kind, std::vector<TuningCase> cases, const TuningOptions& options,
                                        const ParetoOptions& pareto = {});

}  // namespace fsmc::tuning
