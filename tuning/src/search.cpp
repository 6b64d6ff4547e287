#include "fsmc/tuning/search.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>

#include "algorithm_table.hpp"
#include "fsmc/core/errors.hpp"
#include "fsmc/core/uniform_draws.hpp"
#include "messages.hpp"

namespace fsmc::tuning {

namespace {

using detail::require;

using Clock = std::chrono::steady_clock;

using detail::AlgorithmInfo;
using detail::info;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

std::string result_name(int code) { return nlopt_result_to_string(static_cast<nlopt_result>(code)); }

enum class StopReason { none, user, time, stage_time, evaluations, stage_evaluations };

//! The state of one search, shared with NLopt's callbacks through their data pointer.
struct Run {
  const SearchFunction& f;
  const SearchOptions& options;
  std::size_t dimension = 0;
  std::size_t constraint_count = 0;
  Clock::time_point started = Clock::now();
  Clock::time_point deadline = Clock::time_point::max();
  Clock::time_point stage_deadline = Clock::time_point::max();
  int stage_limit = 0;  // evaluations allowed by the end of the current stage
  std::string_view stage = "start";
  nlopt::opt* active = nullptr;
  StopReason stopped = StopReason::none;
  bool user_stopped = false;
  bool time_out = false;
  std::vector<std::vector<double>> points;
  std::vector<SearchValue> values;
  int best = -1;
  Clock::time_point last_progress = Clock::now();

  [[nodiscard]] int evaluations() const { return static_cast<int>(values.size()); }

  //! Whether the search must end before the next evaluation, and why.
  bool must_stop() {
    const Clock::time_point now = Clock::now();
    if (options.stop && options.stop->load(std::memory_order_relaxed)) {
      user_stopped = true;
      stopped = StopReason::user;
    } else if (now >= deadline) {
      time_out = true;
      stopped = StopReason::time;
    } else if (evaluations() >= options.max_evaluations) {
      stopped = StopReason::evaluations;
    } else if (now >= stage_deadline) {
      stopped = StopReason::stage_time;
    } else if (evaluations() >= stage_limit) {
      stopped = StopReason::stage_evaluations;
    } else {
      return false;
    }
    return true;
  }

  //! The value at x: the last one if x is the point just evaluated (NLopt asks for the objective
  //! and the constraints of a point separately), else a new evaluation.
  const SearchValue* lookup(const double* x) const {
    if (points.empty() || !std::equal(x, x + dimension, points.back().begin())) return nullptr;
    return &values.back();
  }

  const SearchValue& evaluate(const double* x) {
    points.emplace_back(x, x + dimension);
    for (double& c : points.back()) c = std::clamp(c, 0.0, 1.0);
    SearchValue v = f(points.back());
    if (!std::isfinite(v.cost)) {
      // A SearchFunction must return finite costs; should one not, it must not poison NLopt.
      v.cost = std::numeric_limits<double>::max();
      v.feasible = false;
    }
    if (v.constraints.size() != constraint_count) {
      v.constraints.resize(constraint_count, std::numeric_limits<double>::max());
      v.feasible = false;
    }
    for (double& g : v.constraints)
      if (!std::isfinite(g)) g = std::numeric_limits<double>::max();
    values.push_back(std::move(v));
    if (best < 0 || better(values.back(), values[static_cast<std::size_t>(best)])) best = evaluations() - 1;
    report(false);
    return values.back();
  }

  [[nodiscard]] const SearchValue& best_value() const { return values[static_cast<std::size_t>(best)]; }

  void report(bool finished) {
    if (!options.progress) return;
    const Clock::time_point now = Clock::now();
    if (!finished && seconds(now - last_progress) < options.progress_interval_s) return;
    last_progress = now;
    const double elapsed = seconds(now - started);
    const int done = evaluations();
    double remaining = done > 0 ? elapsed / done * (options.max_evaluations - done) : 0.0;
    if (deadline != Clock::time_point::max()) remaining = std::min(remaining, std::max(0.0, seconds(deadline - now)));
    (*options.progress)({.stage = finished ? std::string_view("done") : stage,
                      .evaluations = done,
                      .max_evaluations = options.max_evaluations,
                      .best_cost = best >= 0 ? best_value().cost : 0.0,
                      .best_feasible = best >= 0 && best_value().feasible,
                      .elapsed_s = elapsed,
                      .remaining_s = finished ? 0.0 : remaining,
                      .finished = finished});
  }
};

double objective_callback(unsigned, const double* x, double*, void* data) {
  Run& run = *static_cast<Run*>(data);
  if (const SearchValue* known = run.lookup(x)) return known->cost;
  if (run.must_stop()) {
    run.active->force_stop();
    return run.best_value().cost;
  }
  return run.evaluate(x).cost;
}

void constraints_callback(unsigned m, double* result, unsigned, const double* x, double*, void* data) {
  Run& run = *static_cast<Run*>(data);
  const SearchValue* value = run.lookup(x);
  if (!value) {
    if (run.must_stop()) {
      run.active->force_stop();
      std::fill(result, result + m, 0.0);
      return;
    }
    value = &run.evaluate(x);
  }
  std::copy(value->constraints.begin(), value->constraints.end(), result);
}

//! One NLopt run from x of at most `budget` evaluations, until `stage_deadline`.
SearchStage run_stage(Run& run, Algorithm algorithm, std::string name, std::vector<double> x, int budget,
                      Clock::time_point stage_deadline, unsigned seed_offset) {
  const SearchOptions& o = run.options;
  const AlgorithmInfo& a = info(algorithm);
  const auto n = static_cast<unsigned>(run.dimension);
  const bool wrap = run.constraint_count > 0 && !a.constraints;
  SearchStage stage{.name = std::move(name), .algorithm = algorithm, .augmented_lagrangian = wrap};
  const int before = run.evaluations();
  const Clock::time_point began = Clock::now();
  run.stage = a.global ? "global" : "local";
  run.stage_limit = before + budget;
  run.stage_deadline = stage_deadline;
  run.stopped = StopReason::none;

  try {
    nlopt::opt inner(a.nlopt, n);
    std::optional<nlopt::opt> auglag;
    if (wrap) auglag.emplace(nlopt::AUGLAG, n);
    for (nlopt::opt* opt : {&inner, auglag ? &*auglag : nullptr}) {
      if (!opt) continue;
      opt->set_lower_bounds(0.0);
      opt->set_upper_bounds(1.0);
      opt->set_maxeval(budget);
      if (!a.global) {
        opt->set_xtol_abs(o.x_tolerance);
        opt->set_ftol_rel(o.f_tolerance);
      } else if (wrap) {
        // AUGLAG restarts its subsidiary for every multiplier update; a global one needs a
        // tolerance to end each of those runs before the whole budget.
        opt->set_ftol_rel(o.f_tolerance);
      }
    }
    if (!a.global) inner.set_initial_step(o.initial_step);
    if (a.global && o.population > 0) inner.set_population(static_cast<unsigned>(o.population));
    if (auglag) auglag->set_local_optimizer(inner);  // copies inner
    nlopt::opt& outer = auglag ? *auglag : inner;
    outer.set_min_objective(objective_callback, &run);
    if (run.constraint_count > 0)
      outer.add_inequality_mconstraint(constraints_callback, &run,
                                       std::vector<double>(run.constraint_count, o.constraint_tolerance));
    run.active = &outer;
    nlopt::srand(static_cast<unsigned long>(o.seed + seed_offset));
    double f = 0.0;
    try {
      stage.nlopt_result = outer.optimize(x, f);
    } catch (const nlopt::forced_stop&) {
      stage.nlopt_result = nlopt::FORCED_STOP;
    } catch (const nlopt::roundoff_limited&) {
      stage.nlopt_result = nlopt::ROUNDOFF_LIMITED;
    } catch (const std::bad_alloc&) {
      stage.nlopt_result = nlopt::OUT_OF_MEMORY;
    } catch (const std::invalid_argument& e) {
      stage.nlopt_result = nlopt::INVALID_ARGS;
      stage.nlopt_message = e.what();
    } catch (const std::exception& e) {
      stage.nlopt_result = nlopt::FAILURE;
      stage.nlopt_message = e.what();
    }
    if (stage.nlopt_message.empty() && outer.get_errmsg()) stage.nlopt_message = outer.get_errmsg();
    // Our own budget checks stop NLopt by force; report them as the limits NLopt would have hit.
    if (stage.nlopt_result == nlopt::FORCED_STOP) {
      if (run.stopped == StopReason::evaluations || run.stopped == StopReason::stage_evaluations)
        stage.nlopt_result = nlopt::MAXEVAL_REACHED;
      else if (run.stopped == StopReason::time || run.stopped == StopReason::stage_time)
        stage.nlopt_result = nlopt::MAXTIME_REACHED;
    }
  } catch (const std::exception& e) {  // setting an option failed
    stage.nlopt_result = nlopt::INVALID_ARGS;
    stage.nlopt_message = e.what();
  }
  run.active = nullptr;
  stage.nlopt_result_name = result_name(stage.nlopt_result);
  stage.evaluations = run.evaluations() - before;
  stage.best_cost = run.best_value().cost;
  stage.time_s = seconds(Clock::now() - began);
  return stage;
}

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

//! The local stage's starting points: the best, then the best points far from those chosen, then
//! random ones.
std::vector<std::vector<double>> local_starts(const Run& run) {
  const int wanted = run.options.starts;
  std::vector<std::vector<double>> starts{run.points[static_cast<std::size_t>(run.best)]};
  std::vector<std::size_t> order(run.values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return better(run.values[a], run.values[b]); });
  for (std::size_t i : order) {
    if (static_cast<int>(starts.size()) >= wanted) break;
    const auto& p = run.points[i];
    if (std::all_of(starts.begin(), starts.end(), [&](const auto& s) { return distance(s, p) >= 0.1; }))
      starts.push_back(p);
  }
  std::mt19937_64 generator(run.options.seed);
  while (static_cast<int>(starts.size()) < wanted) {
    std::vector<double> p(run.dimension);
    for (double& c : p) c = uniform_01(generator);
    starts.push_back(std::move(p));
  }
  return starts;
}

//! The start, always evaluated: it fixes the number of constraints and bounds the result.
SearchStage evaluate_start(Run& run, std::span<const double> start) {
  const Clock::time_point began = Clock::now();
  std::vector<double> x0(start.begin(), start.end());
  for (double& c : x0) c = std::clamp(c, 0.0, 1.0);
  run.points.push_back(x0);
  run.values.push_back(run.f(x0));
  SearchValue& v = run.values.back();
  run.constraint_count = v.constraints.size();
  if (!std::isfinite(v.cost)) {
    v.cost = std::numeric_limits<double>::max();
    v.feasible = false;
  }
  run.best = 0;
  run.report(false);
  return {.name = "start", .evaluations = 1, .best_cost = v.cost, .time_s = seconds(Clock::now() - began)};
}

//! How the search ended, by consequence (core/termination.hpp), and the message that says why.
void set_termination(const Run& run, const SearchOptions& options, SearchResult& result) {
  const SearchStage& last = result.stages.back();
  const auto failed_stage = std::find_if(result.stages.begin(), result.stages.end(), [](const SearchStage& s) {
    return s.nlopt_result == nlopt::FAILURE || s.nlopt_result == nlopt::INVALID_ARGS ||
           s.nlopt_result == nlopt::OUT_OF_MEMORY;
  });
  std::ostringstream m;
  if (run.user_stopped) {
    result.termination = TerminationType::user_stop;
    m << "stopped on request after " << result.evaluations << " evaluations";
  } else if (run.time_out) {
    result.termination = TerminationType::budget_reached;
    result.budget = Budget::time;
    m << "the time budget of " << options.max_time_s << " s ran out after " << result.evaluations << " evaluations";
  } else if (failed_stage != result.stages.end()) {
    result.termination = TerminationType::failure;
    m << "NLopt failed in the " << failed_stage->name << " stage (" << failed_stage->nlopt_result_name
      << (failed_stage->nlopt_message.empty() ? "" : ": " + failed_stage->nlopt_message) << ")";
  } else if (result.evaluations >= options.max_evaluations) {
    result.termination = TerminationType::budget_reached;
    result.budget = Budget::evaluations;
    m << "the budget of " << options.max_evaluations << " evaluations is used up";
  } else {
    result.termination = TerminationType::converged;
    m << "the " << last.name << " stage converged (" << last.nlopt_result_name << ") after " << result.evaluations
      << " evaluations";
  }
  result.message = m.str();
}

}  // namespace

SearchResult search(const SearchFunction& f, std::span<const double> start, const SearchOptions& options) {
  validate(options);
  require(!start.empty(), "the search needs at least one free parameter");
  Run run{.f = f, .options = options, .dimension = start.size()};
  if (std::isfinite(options.max_time_s))
    run.deadline = run.started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.max_time_s));

  SearchResult result;
  result.stages.push_back(evaluate_start(run, start));

  const auto time_left = [&] { return run.deadline == Clock::time_point::max() ? Clock::duration::max() : run.deadline - Clock::now(); };
  const auto stage_end = [&](double share) {
    if (run.deadline == Clock::time_point::max()) return Clock::time_point::max();
    return Clock::now() + std::chrono::duration_cast<Clock::duration>(time_left() * share);
  };
  unsigned seed_offset = 0;
  auto over = [&] { return run.user_stopped || run.time_out || run.evaluations() >= options.max_evaluations; };

  if (options.global_algorithm != Algorithm::none && !over()) {
    const int budget = static_cast<int>(std::floor(options.global_share * (options.max_evaluations - 1)));
    if (budget > 0)
      result.stages.push_back(run_stage(run, options.global_algorithm, "global", run.points[static_cast<std::size_t>(run.best)],
                                        budget, stage_end(options.global_share), seed_offset++));
  }
  if (options.local_algorithm != Algorithm::none && !over()) {
    const auto starts = local_starts(run);
    for (std::size_t i = 0; i < starts.size() && !over(); ++i) {
      const int left = static_cast<int>(starts.size() - i);
      const int budget = (options.max_evaluations - run.evaluations()) / left;
      if (budget <= 0) continue;
      result.stages.push_back(run_stage(run, options.local_algorithm,
                                        starts.size() == 1 ? "local" : "local " + std::to_string(i + 1), starts[i],
                                        budget, stage_end(1.0 / left), seed_offset++));
    }
  }

  result.best_evaluation = run.best;
  result.best_x = run.points[static_cast<std::size_t>(run.best)];
  result.best = run.best_value();
  result.evaluations = run.evaluations();
  result.time_s = seconds(Clock::now() - run.started);
  result.nlopt_result = result.stages.back().nlopt_result;
  result.nlopt_result_name = result.stages.back().nlopt_result_name;
  set_termination(run, options, result);
  run.report(true);
  return result;
}

}  // namespace fsmc::tuning
