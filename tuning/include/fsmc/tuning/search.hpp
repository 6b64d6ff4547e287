// The search itself: NLopt on the unit box [0, 1]^n, knowing nothing of controllers. It minimises
// any SearchFunction (cost, optional constraint values g <= 0, feasibility) in stages:
//   1. the starting point, evaluated first, so that the result is never worse than the start;
//   2. a global stage (default GN_CRS2_LM) on a share of the budget;
//   3. a local polish (default LN_BOBYQA) from the best point, or from several (multi-start).
// With constraints, an algorithm that cannot take them (CRS2, DIRECT, BOBYQA, Subplex, ...) runs
// inside NLopt's augmented Lagrangian (AUGLAG); COBYLA and ISRES take them natively.
//
// Budgets: a total number of evaluations (deterministic: the same seed gives the same points) and
// a wall time (not deterministic; whichever ends first ends the search). A stop flag (Ctrl-C)
// is checked before every evaluation; the search then force-stops NLopt and returns the best so
// far. The best point is the feasible one of least cost, else the one of least violation.
//
// Randomness: NLopt's stochastic algorithms (CRS2, ISRES, ESCH, random multi-starts) draw from
// NLopt's own generator, which nlopt_srand(seed) resets before every stage (it is thread-local in
// NLopt's build), and from a std::mt19937_64 of our own for the extra starts.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fsmc/core/enum_names.hpp"
#include "fsmc/core/option_fields.hpp"
#include "fsmc/core/termination.hpp"

namespace fsmc::tuning {

enum class Algorithm {
  none,        //!< skip the stage
  crs2_lm,     //!< GN_CRS2_LM: controlled random search with local mutation (global)
  direct_l,    //!< GN_DIRECT_L: locally biased DIRECT, deterministic (global)
  isres,       //!< GN_ISRES: evolution strategy, takes constraints natively (global)
  esch,        //!< GN_ESCH: evolutionary (global)
  bobyqa,      //!< LN_BOBYQA: bounded quadratic models (local)
  sbplx,       //!< LN_SBPLX: Subplex, Nelder-Mead on subspaces (local, robust to kinks)
  neldermead,  //!< LN_NELDERMEAD (local)
  cobyla,      //!< LN_COBYLA: linear models, takes constraints natively (local)
};

}  // namespace fsmc::tuning

//! Our name ("crs2_lm"), then NLopt's ("GN_CRS2_LM"), which parse_enum also accepts.
template <>
struct fsmc::EnumNames<fsmc::tuning::Algorithm> {
  using A = fsmc::tuning::Algorithm;
  static constexpr std::array<EnumWord<A>, 17> words{{
      {A::none, "none"},           {A::crs2_lm, "crs2_lm"},     {A::direct_l, "direct_l"},
      {A::isres, "isres"},         {A::esch, "esch"},           {A::bobyqa, "bobyqa"},
      {A::sbplx, "sbplx"},         {A::neldermead, "neldermead"}, {A::cobyla, "cobyla"},
      {A::crs2_lm, "GN_CRS2_LM"},  {A::direct_l, "GN_DIRECT_L"}, {A::isres, "GN_ISRES"},
      {A::esch, "GN_ESCH"},        {A::bobyqa, "LN_BOBYQA"},    {A::sbplx, "LN_SBPLX"},
      {A::neldermead, "LN_NELDERMEAD"}, {A::cobyla, "LN_COBYLA"},
  }};
  static constexpr std::string_view also = "(or NLopt's name, e.g. GN_CRS2_LM)";
};

namespace fsmc::tuning {

[[nodiscard]] bool is_global(Algorithm algorithm) noexcept;
[[nodiscard]] bool takes_constraints(Algorithm algorithm) noexcept;

//! What one evaluation returns to the search.
struct SearchValue {
  double cost = 0.0;               //!< finite
  std::vector<double> constraints; //!< g_i(x) <= 0 when met; the same count at every point
  bool feasible = true;            //!< every g_i <= 0 and nothing failed
};

//! Must not throw; x has the dimension of the start point, every coordinate in [0, 1].
using SearchFunction = std::function<SearchValue(std::span<const double> x)>;

struct SearchProgress {
  std::string_view stage;  //!< "start", "global", "local"
  int evaluations = 0;
  int max_evaluations = 0;
  double best_cost = 0.0;
  bool best_feasible = true;
  double elapsed_s = 0.0;
  double remaining_s = 0.0;  //!< estimate: the sooner of the time budget and the evaluations left
  bool finished = false;     //!< the last report, after the search
};

//! Receives the progress reports (Ceres' IterationCallback pattern: the options hold a pointer,
//! the caller owns the callback and keeps it alive for the search).
class ProgressCallback {
public:
  virtual ~ProgressCallback() = default;
  virtual void operator()(const SearchProgress& progress) = 0;
};

struct SearchOptions {
  //! The global stage; none skips it (a local search from the start only).
  Algorithm global_algorithm = Algorithm::crs2_lm;
  //! The local polish; none skips it.
  Algorithm local_algorithm = Algorithm::bobyqa;

  //! Total evaluations, the start included, >= 1. The main knob of cost and quality.
  int max_evaluations = 600;
  //! Share of the evaluations (and of the time budget) given to the global stage, in [0, 1];
  //! what it leaves unused goes to the local stage.
  double global_share = 0.6;
  //! Wall-time budget in s, > 0; infinity for none. Not reproducible: prefer evaluations.
  double max_time_s = std::numeric_limits<double>::infinity();

  //! Seeds NLopt's generator before each stage and our own for extra starts.
  std::uint64_t seed = 1;
  //! Local polishes, >= 1: from the best point, then from the best points at least 0.1 apart
  //! (in the unit box) from the ones chosen, then from random points; each gets an equal share
  //! of what is left, so budget a converged polish leaves goes to the next. Three: on a
  //! controller's cost, whose optimum often sits next to a stability cliff, the first polish
  //! tends to stop early a little above it.
  int starts = 3;
  //! Population of CRS2 / ISRES / ESCH; 0: NLopt's default (10 (n + 1) for CRS2, 20 (n + 1) ISRES).
  int population = 0;

  //! The local stage stops when a step moves every coordinate by less than this (unit box:
  //! 1e-4 is 0.01 % of each box, 0.04 % in ratio for a gain spanning four decades)...
  double x_tolerance = 1e-4;
  //! ... or improves the cost by less than this fraction.
  double f_tolerance = 1e-6;
  //! Local stage's first step, as a share of the box, in (0, 1].
  double initial_step = 0.05;
  //! Tolerance NLopt grants each constraint value g_i (the constraints are relative: g = m / goal - 1).
  double constraint_tolerance = 1e-6;

  //! Checked before every evaluation; when it reads true the search stops with the best so far.
  const std::atomic<bool>* stop = nullptr;
  //! Called about every progress_interval_s from the evaluating thread, and once at the end;
  //! nullptr: no reports. Not owned.
  ProgressCallback* progress = nullptr;
  double progress_interval_s = 1.0;
};

//! SearchOptions described once (core/option_fields.hpp): validation, result.json and tune's
//! flags walk it. (stop and progress are the caller's hooks, not options a user sets.)
inline constexpr std::array<OptionField<SearchOptions, Algorithm>, 13> search_option_fields{{
    {"global_algorithm", "--global", "", OptionRule::any, "Global stage", &SearchOptions::global_algorithm},
    {"local_algorithm", "--local", "", OptionRule::any, "Local stage", &SearchOptions::local_algorithm},
    {"max_evaluations", "--max-evals", "", OptionRule::at_least_one, "Evaluation budget (per point with --pareto)",
     &SearchOptions::max_evaluations},
    {"global_share", "", "", OptionRule::fraction, "Share of the budget for the global stage",
     &SearchOptions::global_share},
    {"max_time_s", "--max-time", "s", OptionRule::positive_or_infinite, "Wall-time budget (default: none)",
     &SearchOptions::max_time_s},
    {"seed", "--seed", "", OptionRule::any, "Seed of the stochastic stages", &SearchOptions::seed},
    {"starts", "--starts", "", OptionRule::at_least_one, "Local polishes from distinct points (multi-start)",
     &SearchOptions::starts},
    {"population", "", "", OptionRule::non_negative, "Population of the global stage (0: NLopt's)",
     &SearchOptions::population},
    {"x_tolerance", "", "", OptionRule::non_negative, "Local stage's step tolerance (unit box)",
     &SearchOptions::x_tolerance},
    {"f_tolerance", "", "", OptionRule::non_negative, "Local stage's relative cost tolerance",
     &SearchOptions::f_tolerance},
    {"initial_step", "", "", OptionRule::step_fraction, "Local stage's first step (share of the box)",
     &SearchOptions::initial_step},
    {"constraint_tolerance", "", "", OptionRule::non_negative, "Tolerance on each constraint",
     &SearchOptions::constraint_tolerance},
    {"progress_interval_s", "", "s", OptionRule::non_negative, "Seconds between progress reports",
     &SearchOptions::progress_interval_s},
}};

//! Throws InputError naming the option (its member, or its flag with FieldNames::flag) unless
//! every option keeps its rule, and unless the global and local algorithms are of their kind.
void validate(const SearchOptions& options, FieldNames names = FieldNames::member);

struct SearchStage {
  std::string name;  //!< "start", "global", "local 1", ...
  Algorithm algorithm = Algorithm::none;
  bool augmented_lagrangian = false;  //!< wrapped in AUGLAG for the constraints
  int evaluations = 0;
  int nlopt_result = 0;           //!< NLopt's result code (1..6 success, < 0 failure)
  std::string nlopt_result_name;  //!< "NLOPT_MAXEVAL_REACHED", ...
  std::string nlopt_message;      //!< NLopt's error message, if any
  double best_cost = 0.0;         //!< the best cost when the stage ended
  double time_s = 0.0;
};

struct SearchResult {
  std::vector<double> best_x;
  SearchValue best;
  int best_evaluation = 0;  //!< 0-based index of the best point among all evaluations
  int evaluations = 0;
  double time_s = 0.0;
  //! converged, budget_reached (evaluations or time), user_stop or failure (core/termination.hpp).
  TerminationType termination = TerminationType::failure;
  Budget budget = Budget::none;
  std::string message;
  //! Of the last stage that ran.
  int nlopt_result = 0;
  std::string nlopt_result_name;
  std::vector<SearchStage> stages;
};

//! Minimises f over [0, 1]^n from `start` (clamped into the box). Throws InputError for invalid
//! options or an empty start; never for what NLopt or f do.
[[nodiscard]] SearchResult search(const SearchFunction& f, std::span<const double> start, const SearchOptions& options);

//! Whether a is a better point than b: feasible beats infeasible; then the lower cost (both
//! feasible) or the lower largest violation (both infeasible).
[[nodiscard]] bool better(const SearchValue& a, const SearchValue& b) noexcept;

}  // namespace fsmc::tuning
