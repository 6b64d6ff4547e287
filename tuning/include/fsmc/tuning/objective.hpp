// What a set of gains is worth: the cost the tuner minimises. One evaluation simulates the robot
// (all three legs) on every case of the set and scores each case c as
//   J_c = w_error E_c / E_ref + w_chatter C_c / C_ref + w_saturation s_c
// E_c: the tracking measure over the legs (iae, ise, itae: mean over the legs; rms: over all legs'
// samples; max_abs_error: max over the legs), on the joint errors (rad) or on |C - C_d| (mm);
// C_c: the chattering, the legs' mean total variation of u per second (V/s); s_c: the legs' mean
// share of samples at the actuator limit. E_ref and C_ref are E and C of the reference (starting)
// gains on the first case, so the weights have no units, the starting gains cost w_error +
// w_chatter on it, and every case is measured on the same scale; or they are given (options).
// The cases' costs are aggregated as their mean or their maximum (worst case), and so are the
// reported parts.
//
// A divergent or non-finite run never reaches the optimiser as an exception or a NaN: the case
// costs divergence_cost (2 - t_div / T), finite, larger for an earlier divergence so that even
// inside a divergent region the search sees which way is better.
//
// Hard goals (max |e| <= max_error, peak |u| <= max_u) are returned as constraint values
// g = measured / goal - 1 (<= 0 when met), for NLopt's constrained algorithms.
//
// The legs run in parallel on workers started once with the objective (one evaluation at a
// time; a copy of the objective shares them): in joint space the set's
// legs are cut into one contiguous share per thread, each share run in batches of up to four
// legs interleaved (their chains overlap in the processor; simulate_legs_metrics), so the
// threads' loads differ by one leg, not by one case; in task space every leg runs on its own.
// Each leg writes only its own slot and the reduction runs in a fixed order, so any thread
// count gives bit-identical results.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fsmc/core/enum_names.hpp"
#include "fsmc/core/option_fields.hpp"
#include "fsmc/core/scenario.hpp"
#include "fsmc/tuning/cases.hpp"
#include "fsmc/tuning/prepared_case.hpp"

namespace fsmc {
class ForkJoin;  // fork_join.hpp: the threads an Objective's evaluations share
}

namespace fsmc::tuning {

enum class ErrorMeasure { iae, ise, itae, rms, max_abs_error };
enum class ErrorSpace { joint, task };
enum class Aggregation { mean, worst };

}  // namespace fsmc::tuning

template <>
struct fsmc::EnumNames<fsmc::tuning::ErrorMeasure> {
  using M = fsmc::tuning::ErrorMeasure;
  static constexpr std::array<EnumWord<M>, 5> words{
      {{M::iae, "iae"}, {M::ise, "ise"}, {M::itae, "itae"}, {M::rms, "rms"}, {M::max_abs_error, "max_abs_error"}}};
};
template <>
struct fsmc::EnumNames<fsmc::tuning::ErrorSpace> {
  using S = fsmc::tuning::ErrorSpace;
  static constexpr std::array<EnumWord<S>, 2> words{{{S::joint, "joint"}, {S::task, "task"}}};
};
template <>
struct fsmc::EnumNames<fsmc::tuning::Aggregation> {
  using A = fsmc::tuning::Aggregation;
  static constexpr std::array<EnumWord<A>, 2> words{{{A::mean, "mean"}, {A::worst, "worst"}}};
};

namespace fsmc::tuning {

struct ObjectiveOptions {
  //! The tracking measure E. iae (rad s) weighs the whole run evenly; ise punishes large errors;
  //! itae the late ones (settling); rms is ise per second; max_abs_error the single worst sample.
  ErrorMeasure measure = ErrorMeasure::iae;

  //! joint: the legs' errors e = y - y_d in rad (cheap). task: the end point's |C - C_d| in mm,
  //! by forward kinematics at every sample (dearer than the joint errors).
  ErrorSpace space = ErrorSpace::joint;

  //! w_error, w_chatter >= 0, not both 0 unless a hard goal is set. 1 and 0.1: tracking first,
  //! chattering a tenth as important relative to the starting gains.
  double error_weight = 1.0;
  double chatter_weight = 0.1;

  //! w_saturation >= 0, per unit share of samples at the actuator limit: 10 makes 1 % of the run
  //! at the limit cost 0.1, as much as doubling the chattering at the default weights.
  double saturation_weight = 10.0;

  //! > 0. What a divergent case costs, times (2 - t_div / T). Far above any tracking cost (which is
  //! ~1 at the start), so no divergent point ever looks good, yet finite.
  double divergence_cost = 1e3;

  //! How the cases' costs combine: mean (average performance) or worst (the minimax design).
  Aggregation aggregation = Aggregation::mean;

  //! Hard goal: max |e| over all legs and cases <= max_error (rad; mm in task space), > 0.
  std::optional<double> max_error;
  //! Hard goal: peak |u| over all legs and cases <= max_u_v, V, > 0.
  std::optional<double> max_u_v;

  //! E_ref (the measure's units) and C_ref (V/s) given instead of measured on the reference
  //! gains, each finite and > 0: one yardstick for several controllers whose tunings are to be
  //! compared (the study), where scaling each by its own start would weigh chattering differently
  //! for each. The reference gains must still track the first case.
  std::optional<double> error_reference;
  std::optional<double> chatter_reference;

  //! Threads for the legs of one evaluation; 0: std::thread::hardware_concurrency().
  int threads = 0;
};

//! ObjectiveOptions described once (core/option_fields.hpp). The weights have no flag of their
//! own: `tune --weights error=W,chatter=W,saturation=W` sets them together (parse_weights).
inline constexpr std::array<OptionField<ObjectiveOptions, ErrorMeasure, ErrorSpace, Aggregation>, 12>
    objective_option_fields{{
        {"measure", "--measure", "", OptionRule::any, "Tracking measure", &ObjectiveOptions::measure},
        {"space", "", "", OptionRule::any, "Where the error is measured", &ObjectiveOptions::space},
        {"error_weight", "", "", OptionRule::non_negative, "Weight of the tracking error", &ObjectiveOptions::error_weight},
        {"chatter_weight", "", "", OptionRule::non_negative, "Weight of the chattering", &ObjectiveOptions::chatter_weight},
        {"saturation_weight", "", "", OptionRule::non_negative, "Weight of the share of samples at the limit",
         &ObjectiveOptions::saturation_weight},
        {"divergence_cost", "", "", OptionRule::positive, "What a divergent case costs",
         &ObjectiveOptions::divergence_cost},
        {"aggregation", "--aggregate", "", OptionRule::any, "How the robust set's costs combine",
         &ObjectiveOptions::aggregation},
        {"max_error", "--max-error", "rad; mm with --task-space", OptionRule::positive,
         "Hard goal max |e| <= E: minimise chattering under it", &ObjectiveOptions::max_error},
        {"max_u_v", "--max-u", "V", OptionRule::positive, "Hard goal peak |u| <= U", &ObjectiveOptions::max_u_v},
        {"error_reference", "", "", OptionRule::positive, "E_ref given instead of measured",
         &ObjectiveOptions::error_reference},
        {"chatter_reference", "", "V/s", OptionRule::positive, "C_ref given instead of measured",
         &ObjectiveOptions::chatter_reference},
        {"threads", "--threads", "", OptionRule::non_negative, "Threads per evaluation (0: all cores)",
         &ObjectiveOptions::threads},
    }};

//! Throws InputError naming the option (its member, or its flag with FieldNames::flag) unless
//! every option keeps its rule, something is to be minimised, and the weights' sum stays a tenth
//! of the divergence cost (see above).
void validate(const ObjectiveOptions& options, FieldNames names = FieldNames::member);

//! Sets the weights named in "error=1,chatter=0.1[,saturation=10]" (any subset, any order; the
//! others keep their values). Throws InputError naming `what` (e.g. "--weights") and the text
//! for an unknown name, a malformed item, or a weight that is not finite and >= 0.
void parse_weights(std::string_view text, ObjectiveOptions& options, const std::string& what);

struct CaseCost {
  bool diverged = false;
  double diverged_at_s = 0.0;  //!< the earliest leg's divergence time (0 for gains the law rejects)
  std::string divergence;      //!< the SimulationDiverged (or InputError) message when diverged
  double error = 0.0;       //!< E_c in the measure's units
  double chattering = 0.0;  //!< C_c, V/s
  double saturated_fraction = 0.0;
  double max_abs_error = 0.0;  //!< rad (mm in task space)
  double peak_u = 0.0;         //!< V
  double error_ratio = 0.0;    //!< E_c / E_ref
  double chatter_ratio = 0.0;  //!< C_c / C_ref
  double error_term = 0.0;     //!< w_error E_c / E_ref
  double chatter_term = 0.0;
  double penalty = 0.0;  //!< saturation, or the divergence cost
  double cost = 0.0;
};

struct Evaluation {
  double cost = 0.0;  //!< aggregated J; always finite
  double error_ratio = 0.0;    //!< aggregated E_c / E_ref (unweighted: the Pareto front's axes)
  double chatter_ratio = 0.0;  //!< aggregated C_c / C_ref
  double error = 0.0;          //!< aggregated E_c, in the measure's units (the ratio's numerator)
  double chattering = 0.0;     //!< aggregated C_c, V/s
  double error_term = 0.0;
  double chatter_term = 0.0;
  double penalty = 0.0;
  double max_abs_error = 0.0;  //!< over all cases that ran to the end
  double peak_u = 0.0;
  //! One per hard goal set, in the order max_error, max_u: g <= 0 when met; finite.
  std::vector<double> constraints;
  bool diverged = false;  //!< some case diverged
  bool feasible = true;   //!< nothing diverged and every hard goal is met
  std::vector<CaseCost> cases;
};

class Objective {
public:
  //! Prepares every case (PreparedCase) and computes E_ref, C_ref from `reference_gains` on the
  //! first case. Throws InputError for an empty set, invalid options, a case that does not
  //! validate, or reference gains that diverge on the first case (or give E_ref or C_ref = 0
  //! while its weight is > 0): start from gains that track.
  Objective(ControllerKind kind, std::vector<TuningCase> cases, const ControllerGains& reference_gains,
            ObjectiveOptions options = {});

  //! The cost of `gains`; never throws for gains that diverge or that the law rejects (those
  //! cost as a divergence at t = 0). Not reentrant: one evaluation at a time.
  [[nodiscard]] Evaluation evaluate(const ControllerGains& gains);

  //! New weights for later evaluations (the Pareto sweep); validated as the options are.
  void set_weights(double error_weight, double chatter_weight);

  [[nodiscard]] ControllerKind kind() const noexcept { return kind_; }
  [[nodiscard]] const ObjectiveOptions& options() const noexcept { return options_; }
  [[nodiscard]] double error_reference() const noexcept { return error_reference_; }
  [[nodiscard]] double chatter_reference() const noexcept { return chatter_reference_; }
  [[nodiscard]] const std::vector<PreparedCase>& cases() const noexcept { return cases_; }
  //! Threads one evaluation uses: options.threads (or the cores) capped at the number of legs.
  [[nodiscard]] int threads() const noexcept;

private:
  struct LegOutcome {
    bool diverged = false;
    double diverged_at_s = 0.0;
    std::string divergence;
    LegMetrics metrics;
  };

  void run_legs(const std::vector<std::unique_ptr<Controller>>& controllers);
  void run_cases(const std::vector<std::unique_ptr<Controller>>& controllers);
  void run_task_space(const std::vector<std::unique_ptr<Controller>>& controllers);
  [[nodiscard]] CaseCost score_case(std::size_t c, const std::string& controller_failure) const;

  ControllerKind kind_;
  ObjectiveOptions options_;
  std::vector<PreparedCase> cases_;
  //! The evaluations' threads; their number is threads().
  std::shared_ptr<ForkJoin> pool_;
  double error_reference_ = 1.0;
  double chatter_reference_ = 1.0;
  // Scratch, sized once: every case's three leg traces (task space only; joint space keeps no
  // trace), the legs' outcomes, the task-space errors.
  std::vector<std::vector<LegTrace>> traces_;     // per case, per leg (task space only)
  std::vector<std::vector<LegOutcome>> outcomes_;  // per case, per leg
  //! Every (case, leg) of the set in case order: the units of work.
  std::vector<std::pair<std::size_t, int>> legs_;
  std::vector<std::vector<double>> task_error_mm_;
  std::vector<ErrorMetrics> task_metrics_;
};

//! E and C of one set of gains on one case, as the objective measures them.
struct ReferenceMeasures {
  double error = 0.0;       //!< E, the measure's units
  double chattering = 0.0;  //!< C, V/s
};

//! What an Objective on `tuning_case` first takes as E_ref, C_ref from `gains` (options' measure
//! and space; its given references ignored): a yardstick for several tunings to share. Throws
//! InputError as the Objective's constructor does.
[[nodiscard]] ReferenceMeasures reference_measures(ControllerKind kind, const TuningCase& tuning_case,
                                                   const ControllerGains& gains, ObjectiveOptions options = {});

}  // namespace fsmc::tuning
