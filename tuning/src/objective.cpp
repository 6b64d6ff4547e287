#include "fsmc/tuning/objective.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/fork_join.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/core/parse_number.hpp"
#include "fsmc/core/word_list.hpp"
#include "fsmc/core/validation.hpp"
#include "messages.hpp"

namespace fsmc::tuning {

namespace {

double pick(const ErrorMetrics& m, ErrorMeasure measure) {
  switch (measure) {
    case ErrorMeasure::iae: return m.iae;
    case ErrorMeasure::ise: return m.ise;
    case ErrorMeasure::itae: return m.itae;
    case ErrorMeasure::rms: return m.rms;
    case ErrorMeasure::max_abs_error: return m.max_abs_error;
  }
  return m.iae;
}

}  // namespace


void validate(const ObjectiveOptions& o, FieldNames names) {
  validate_options(o, objective_option_fields, names);
  if (o.error_weight == 0.0 && o.chatter_weight == 0.0 && !o.max_error && !o.max_u_v)
    throw InputError("the error and chatter weights are both 0 and no hard goal is set: nothing to minimise");
  // At the yardstick's own performance a stable case costs up to the weights' sum (both ratios 1,
  // every sample saturated). A stable case ten times worse must still cost less than any
  // divergent one, or the optimiser cannot tell them apart (and weights near 1e308 overflow the
  // cost to infinity, which reads as a divergence). Only the weights' ratios shape the optimum.
  const double heaviest = o.error_weight + o.chatter_weight + o.saturation_weight;
  if (!(10.0 * heaviest <= o.divergence_cost))
    throw InputError("the weights error=" + format_number(o.error_weight) + ", chatter=" + format_number(o.chatter_weight) +
                     ", saturation=" + format_number(o.saturation_weight) + " sum to more than " +
                     format_number(o.divergence_cost / 10.0) +
                     ", a tenth of the divergence cost, so a stable run could cost as much as a divergent one; only "
                     "their ratios matter: scale them down");
}

void parse_weights(std::string_view text_view, ObjectiveOptions& o, const std::string& what) {
  const std::string text(text_view);
  if (text.find_first_not_of(" \t") == std::string::npos)
    throw InputError(what + " '" + text + "': expected NAME=NUMBER items (error, chatter, saturation), got nothing");
  std::istringstream items(text);
  for (std::string item; std::getline(items, item, ',');) {
    const auto equals = item.find('=');
    const std::string name = item.substr(0, equals);
    const std::optional<double> number =
        equals == std::string::npos ? std::nullopt : to_number(std::string_view(item).substr(equals + 1));
    if (!number)
      throw InputError(what + " " + quoted_excerpt(text) + ": expected NAME=NUMBER items (error, chatter, saturation), got '" +
                       quoted_excerpt(item) + "'", what);
    const double value = *number;
    if (!(std::isfinite(value) && value >= 0.0))
      throw InputError(what + " " + text + ": the " + name + " weight must be finite and >= 0, got " + item.substr(equals + 1));
    if (name == "error") {
      o.error_weight = value;
    } else if (name == "chatter") {
      o.chatter_weight = value;
    } else if (name == "saturation") {
      o.saturation_weight = value;
    } else {
      throw InputError(what + " " + text + ": unknown weight '" + name + "' (expected error, chatter or saturation)");
    }
  }
}

Objective::Objective(ControllerKind kind, std::vector<TuningCase> cases, const ControllerGains& reference_gains,
                     ObjectiveOptions options)
    : kind_(kind), options_(options) {
  validate(options_);
  if (cases.empty()) throw InputError("tuning: the set of cases is empty");
  cases_.reserve(cases.size());
  // The cases of a set usually share the motion: the first case's references serve them all.
  for (TuningCase& c : cases) cases_.emplace_back(std::move(c), cases_.empty() ? nullptr : &cases_.front());
  traces_.resize(cases_.size());
  outcomes_.resize(cases_.size());
  for (std::size_t c = 0; c < cases_.size(); ++c) {
    if (options_.space == ErrorSpace::task && !cases_[c].mechanism().has_end_point())
      throw InputError("tuning case '" + cases_[c].name() + "': the task-space error needs an end point; the " +
                       std::string(to_string(cases_[c].mechanism().kind())) + " mechanism has none (tune its joints)");
    traces_[c].resize(cases_[c].axes());
    outcomes_[c].resize(cases_[c].axes());
    for (std::size_t leg = 0; leg < cases_[c].axes(); ++leg) legs_.emplace_back(c, static_cast<int>(leg));
  }
  task_error_mm_.resize(cases_.size());
  task_metrics_.resize(cases_.size());
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  pool_ = std::make_shared<ForkJoin>(
      std::min(options_.threads == 0 ? cores : options_.threads, static_cast<int>(legs_.size())));

  // E_ref, C_ref: the reference gains on the first case, read with unit references.
  const Evaluation reference = evaluate(reference_gains);
  const CaseCost& first = reference.cases.front();
  const std::string name = "'" + cases_.front().name() + "'";
  if (first.diverged)
    throw InputError("the starting gains fail on case " + name + " (" + first.divergence +
                     "): start from gains that track it");
  error_reference_ = options_.error_reference.value_or(first.error);
  chatter_reference_ = options_.chatter_reference.value_or(first.chattering);
  set_weights(options_.error_weight, options_.chatter_weight);
}

int Objective::threads() const noexcept { return pool_->threads(); }

void Objective::set_weights(double error_weight, double chatter_weight) {
  ObjectiveOptions changed = options_;
  changed.error_weight = error_weight;
  changed.chatter_weight = chatter_weight;
  validate(changed);
  const std::string name = "'" + cases_.front().name() + "'";
  if (error_weight > 0.0 && !(error_reference_ > 0.0))
    throw InputError("the starting gains track case " + name + " with zero " + std::string(to_string(options_.measure)) +
                     ", so the error term cannot be normalised; set its weight to 0");
  if (chatter_weight > 0.0 && !(chatter_reference_ > 0.0))
    throw InputError("the starting gains do not chatter at all on case " + name +
                     ", so the chatter term cannot be normalised; set its weight to 0");
  options_ = changed;
}

void Objective::run_legs(const std::vector<std::unique_ptr<Controller>>& controllers) {
  if (options_.space == ErrorSpace::joint) {
    run_cases(controllers);
    return;
  }
  pool_->run(legs_.size(), [&](std::size_t i, std::size_t) {
    const auto [c, leg] = legs_[i];
    LegOutcome& out = outcomes_[c][static_cast<std::size_t>(leg)];
    out.diverged = false;
    out.divergence.clear();
    if (!controllers[c]) return;
    try {
      const auto own = controllers[c]->clone();
      const SimulationOptions& sim = cases_[c].scenario().simulation;
      // The end point needs the three legs' angles at every sample: each leg keeps its trace.
      LegTrace& trace = traces_[c][static_cast<std::size_t>(leg)];
      cases_[c].simulate_leg(leg, *own, trace);
      out.metrics = leg_metrics(trace, sim.sample_time_s, sim.u_max_v);
    } catch (const SimulationDiverged& e) {
      out.diverged = true;
      out.diverged_at_s = e.time_s();
      out.divergence = e.what();
    } catch (const std::exception& e) {
      out.diverged = true;
      out.diverged_at_s = 0.0;
      out.divergence = e.what();
    }
  });
}

void Objective::run_cases(const std::vector<std::unique_ptr<Controller>>& controllers) {
  // In joint space only the metrics are kept, accumulated as the legs run (no trace written or
  // read back). The unit of work is the leg, not the case: the set's legs, every case's own in
  // case order, are cut into one contiguous share per thread, and each share runs in batches of
  // up to four legs interleaved (simulate_legs_metrics), so that five cases' fifteen legs split
  // 8 + 7 over two threads where five cases split 3 + 2. Each leg's outcome is its run alone's.
  std::vector<std::unique_ptr<Controller>> own;
  std::vector<LegRun> legs;
  std::vector<std::size_t> case_of;
  own.reserve(legs_.size());
  legs.reserve(legs_.size());
  case_of.reserve(legs_.size());
  for (std::size_t c = 0; c < cases_.size(); ++c) {
    for (LegOutcome& out : outcomes_[c]) {
      out.diverged = false;
      out.divergence.clear();
    }
    if (!controllers[c]) continue;
    for (int leg = 0; leg < static_cast<int>(cases_[c].axes()); ++leg) {
      own.push_back(controllers[c]->clone());
      legs.push_back(cases_[c].leg_run(leg, *own.back()));
      case_of.push_back(c);
    }
  }
  std::vector<LegRunOutcome> ran(legs.size());
  const std::size_t shares = std::min(legs.size(), static_cast<std::size_t>(threads()));
  pool_->run(shares, [&](std::size_t share, std::size_t) {
    const std::size_t first = share * legs.size() / shares, last = (share + 1) * legs.size() / shares;
    simulate_legs_metrics(std::span<const LegRun>(legs).subspan(first, last - first),
                          std::span<LegRunOutcome>(ran).subspan(first, last - first));
  });
  // score_case reads the earliest failure of a case's legs (the first leg on a tie): the one the
  // case run leg by leg in time would have met first.
  for (std::size_t i = 0; i < legs.size(); ++i) {
    LegOutcome& out = outcomes_[case_of[i]][static_cast<std::size_t>(legs[i].leg_number - 1)];
    out.metrics = ran[i].metrics;
    out.diverged = ran[i].failed;
    out.diverged_at_s = ran[i].failed_at_s;
    out.divergence = std::move(ran[i].message);
  }
}

void Objective::run_task_space(const std::vector<std::unique_ptr<Controller>>& controllers) {
  pool_->run(cases_.size(), [&](std::size_t c, std::size_t) {
    const auto& legs = outcomes_[c];
    if (!controllers[c] || std::any_of(legs.begin(), legs.end(), [](const LegOutcome& l) { return l.diverged; }))
      return;
    try {
      cases_[c].task_error_mm(traces_[c], task_error_mm_[c]);
      task_metrics_[c] = error_metrics(task_error_mm_[c], cases_[c].scenario().simulation.sample_time_s);
    } catch (const std::exception&) {
      // The legs ran away without reaching the divergence limit and no longer meet at an end point
      // (as simulate_robot reports it): the NaN makes score_case count the case as diverged.
      task_metrics_[c] = {.iae = std::nan(""), .max_abs_error = std::nan("")};
    }
  });
}

CaseCost Objective::score_case(std::size_t c, const std::string& controller_failure) const {
  CaseCost r;
  const PreparedCase& prepared = cases_[c];
  const double duration = static_cast<double>(prepared.samples() - 1) * prepared.plant().sample_time_s;
  auto diverge = [&](double t, std::string why) {
    r.diverged = true;
    r.diverged_at_s = t;
    r.divergence = std::move(why);
    r.penalty = options_.divergence_cost * (2.0 - std::clamp(t / duration, 0.0, 1.0));
    r.cost = r.penalty;
    return r;
  };
  if (!controller_failure.empty()) return diverge(0.0, controller_failure);
  const auto& legs = outcomes_[c];
  const LegOutcome* first = nullptr;
  for (const LegOutcome& l : legs)
    if (l.diverged && (!first || l.diverged_at_s < first->diverged_at_s)) first = &l;
  if (first) return diverge(first->diverged_at_s, first->divergence);

  double sum = 0.0, sum_squares = 0.0, worst = 0.0;
  const auto count = static_cast<double>(legs.size());  // the means are over the mechanism's legs
  for (const LegOutcome& l : legs) {
    sum += pick(l.metrics.error, options_.measure);
    sum_squares += l.metrics.error.rms * l.metrics.error.rms;
    worst = std::max(worst, l.metrics.error.max_abs_error);
    r.chattering += l.metrics.chattering / count;
    r.saturated_fraction += l.metrics.saturated_fraction / count;
    r.peak_u = std::max(r.peak_u, l.metrics.peak_u);
  }
  if (options_.space == ErrorSpace::task) {
    r.error = pick(task_metrics_[c], options_.measure);
    r.max_abs_error = task_metrics_[c].max_abs_error;
  } else {
    switch (options_.measure) {
      case ErrorMeasure::rms: r.error = std::sqrt(sum_squares / count); break;
      case ErrorMeasure::max_abs_error: r.error = worst; break;
      default: r.error = sum / count; break;
    }
    r.max_abs_error = worst;
  }
  r.error_ratio = r.error / error_reference_;
  r.chatter_ratio = r.chattering / chatter_reference_;
  r.error_term = options_.error_weight * r.error_ratio;
  r.chatter_term = options_.chatter_weight * r.chatter_ratio;
  r.penalty = options_.saturation_weight * r.saturated_fraction;
  r.cost = r.error_term + r.chatter_term + r.penalty;
  if (!std::isfinite(r.cost) || !std::isfinite(r.error_ratio) || !std::isfinite(r.chatter_ratio) ||
      !std::isfinite(r.max_abs_error) || !std::isfinite(r.peak_u)) {
    r = {};
    return diverge(0.0, "the metrics are not finite");
  }
  return r;
}

Evaluation Objective::evaluate(const ControllerGains& gains) {
  const std::size_t n = cases_.size();
  std::vector<std::unique_ptr<Controller>> controllers(n);
  std::vector<std::string> failures(n);
  for (std::size_t c = 0; c < n; ++c) {
    try {
      controllers[c] = cases_[c].make_controller(kind_, gains);
    } catch (const std::exception& e) {
      failures[c] = std::string("the gains are not valid: ") + e.what();
    }
  }
  run_legs(controllers);
  if (options_.space == ErrorSpace::task) run_task_space(controllers);

  Evaluation ev;
  ev.cases.reserve(n);
  for (std::size_t c = 0; c < n; ++c) ev.cases.push_back(score_case(c, failures[c]));

  // Aggregation, in case order.
  const CaseCost* worst_case = &ev.cases.front();
  for (const CaseCost& cc : ev.cases) {
    if (cc.cost > worst_case->cost) worst_case = &cc;
    ev.diverged = ev.diverged || cc.diverged;
    if (!cc.diverged) {
      ev.max_abs_error = std::max(ev.max_abs_error, cc.max_abs_error);
      ev.peak_u = std::max(ev.peak_u, cc.peak_u);
    }
  }
  if (options_.aggregation == Aggregation::worst) {
    ev.cost = worst_case->cost;
    ev.error_ratio = worst_case->error_ratio;
    ev.chatter_ratio = worst_case->chatter_ratio;
    ev.error = worst_case->error;
    ev.chattering = worst_case->chattering;
    ev.error_term = worst_case->error_term;
    ev.chatter_term = worst_case->chatter_term;
    ev.penalty = worst_case->penalty;
  } else {
    for (const CaseCost& cc : ev.cases) {
      ev.cost += cc.cost / static_cast<double>(n);
      ev.error_ratio += cc.error_ratio / static_cast<double>(n);
      ev.chatter_ratio += cc.chatter_ratio / static_cast<double>(n);
      ev.error += cc.error / static_cast<double>(n);
      ev.chattering += cc.chattering / static_cast<double>(n);
      ev.error_term += cc.error_term / static_cast<double>(n);
      ev.chatter_term += cc.chatter_term / static_cast<double>(n);
      ev.penalty += cc.penalty / static_cast<double>(n);
    }
  }

  // Constraints: a divergent case violates every goal by far, and more the earlier it diverged.
  double divergence_violation = 0.0;
  for (const CaseCost& cc : ev.cases)
    if (cc.diverged) divergence_violation = std::max(divergence_violation, cc.penalty / options_.divergence_cost * 1e3);
  auto goal = [&](double measured, double target) {
    const double g = ev.diverged ? divergence_violation : measured / target - 1.0;
    ev.constraints.push_back(g);
    if (g > 0.0) ev.feasible = false;
  };
  if (options_.max_error) goal(ev.max_abs_error, *options_.max_error);
  if (options_.max_u_v) goal(ev.peak_u, *options_.max_u_v);
  if (ev.diverged) ev.feasible = false;
  return ev;
}

ReferenceMeasures reference_measures(ControllerKind kind, const TuningCase& tuning_case, const ControllerGains& gains,
                                     ObjectiveOptions options) {
  // The Objective's own measuring, on this case alone, so that the numbers are those its
  // constructor takes to the bit.
  options.error_reference.reset();
  options.chatter_reference.reset();
  const Objective one(kind, {tuning_case}, gains, options);
  return {.error = one.error_reference(), .chattering = one.chatter_reference()};
}

}  // namespace fsmc::tuning
