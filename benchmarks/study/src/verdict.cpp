#include "fsmc/study/verdict.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "fsmc/core/law_registry.hpp"
#include "fsmc/core/sliding_mode.hpp"
#include "fsmc/study/comparison.hpp"
#include "fsmc/study/summary.hpp"
#include "printed.hpp"

namespace fsmc::study {

namespace {

//! The run's summary; a run that diverged has every measure infinite (it is as bad as it gets).
RunSummary summary_of(const ControllerStudy& c, std::size_t case_index) {
  if (const auto s = summarise(c.runs[case_index])) return *s;
  RunSummary infinite;
  for (const SummaryField& field : summary_fields()) infinite.*field.value = std::numeric_limits<double>::infinity();
  return infinite;
}

//! a / b, undefined (NaN) when the reference b diverged: nothing can be judged against it.
double ratio(double a, double b) { return std::isinf(b) ? std::numeric_limits<double>::quiet_NaN() : a / b; }

//! The largest change of any joint reference over the motion, rad: from the references of the
//! nominal case itself, whatever the runs did.
double joint_excursion(const StudyResult& r) {
  const Scenario& s = r.cases.front().scenario;
  const ReferenceTable references = sample_references(ParallelRobot(s.geometry()), s.task_motion(), s.simulation.sample_time_s);
  double excursion = 0.0;
  for (const auto& leg : references.legs) {
    const auto [lo, hi] = std::minmax_element(leg.begin(), leg.end(), [](const JointReference& a, const JointReference& b) {
      return a.position < b.position;
    });
    excursion = std::max(excursion, hi->position - lo->position);
  }
  return excursion;
}

std::string num(double x) { return detail::printed(x, "%.3g"); }

//! Fills ratios and the fuzzy ratio from `ratio_of(controller)`; lower is better.
template <typename F>
void rate(const StudyResult& r, ClaimCheck& check, F&& ratio_of) {
  for (const ControllerStudy& c : r.controllers) {
    const double value = ratio_of(c);
    check.ratios.emplace_back(c.name, value);
    if (c.name == "fuzzy") check.fuzzy_ratio = value;
  }
  check.supported = check.fuzzy_ratio < check.threshold;
}

//! "boundary 0.001, super_twisting 0.01, pid 0.002": the ratio of every controller but fuzzy.
std::string others(const ClaimCheck& check) {
  std::string text;
  for (const auto& [name, ratio] : check.ratios) {
    if (name == "fuzzy") continue;
    text += (text.empty() ? "" : ", ") + name + " " + num(ratio);
  }
  return text;
}

std::string best_of(const ClaimCheck& check) {
  const std::pair<std::string, double>* best = nullptr;
  for (const auto& entry : check.ratios)
    if (!std::isnan(entry.second) && (!best || entry.second < best->second)) best = &entry;
  return best ? best->first + " (" + num(best->second) + ")" : "none";
}

//! "Below the threshold: boundary, fuzzy." or "No controller is below the threshold."
std::string passing(const ClaimCheck& check) {
  std::string names;
  for (const auto& [name, ratio] : check.ratios)
    if (ratio < check.threshold) names += (names.empty() ? "" : ", ") + name;
  return names.empty() ? "No controller is below the threshold." : "Below the threshold: " + names + ".";
}

//! The sentences every finding starts with: the fuzzy ratio, the threshold, the judgement, the
//! others and who passes.
std::string judgement(const ClaimCheck& check) {
  if (std::isnan(check.fuzzy_ratio))
    return "Fuzzy SMC: n/a (a run this measure needs diverged), so the claim cannot be judged for it. The others: " +
           others(check) + ". " + passing(check);
  return "Fuzzy SMC: " + num(check.fuzzy_ratio) + " against the threshold " + num(check.threshold) + ", so the claim is " +
         (check.supported ? "supported" : "not supported") + ". The others: " + others(check) + "; best: " +
         best_of(check) + ". " + passing(check);
}


//! The Monte Carlo spread of `measure` for fuzzy SMC and the best other law, in words.
std::string spread_sentence(const std::vector<MonteCarloSpread>& spreads, Spread MonteCarloSpread::*measure,
                            const char* what, const char* unit) {
  if (spreads.empty() || spreads.front().truths == 0) return "";
  std::ostringstream f;
  f << " Over " << spreads.front().truths << " Monte Carlo truths, " << what << " (median / 95th percentile, " << unit
    << "):";
  for (const MonteCarloSpread& s : spreads)
    f << " " << s.controller << " " << num((s.*measure).median) << " / " << num((s.*measure).p95)
      << (s.diverged ? " (" + std::to_string(s.diverged) + " diverged)" : "") << (&s == &spreads.back() ? "." : ";");
  return f.str();
}

std::string matched_sentence(const MatchedComparison& matched) {
  std::ostringstream f;
  f << " On the truth, the Pareto points tuned on the model: ";
  if (matched.shared_levels == 0)
    f << "the fuzzy and boundary-layer fronts share no range of chattering; ";
  else
    f << "at matched chattering fuzzy SMC's iae is below the boundary layer's at " << matched.fuzzy_better_than_boundary.size()
      << " of " << matched.shared_levels << " shared levels; ";
  f << matched.boundary_points_dominated_by_fuzzy << " of the boundary layer's " << matched.boundary_points
    << " points are dominated by a fuzzy point (both measures no worse), " << matched.fuzzy_points_dominated_by_boundary
    << " of fuzzy's " << matched.fuzzy_points << " by a boundary-layer point.";
  return f.str();
}

//! What every claim's check reads: the study, its two protagonists on the nominal truth, and the
//! Monte Carlo and matched-chattering evidence.
struct ClaimContext {
  const StudyResult& r;
  const ControllerStudy& fuzzy;
  const ControllerStudy& classic;
  std::vector<MonteCarloSpread> spreads;
  MatchedComparison matched;
  std::size_t nominal;
  RunSummary fuzzy_nominal;
  RunSummary classic_nominal;
};

//! The laws besides fuzzy SMC whose u does not jump with sgn(S), by title in the registry's order:
//! "boundary layer, super-twisting, PID, integral SMC".
std::string smooth_laws_text() {
  std::string text;
  for (ControllerKind kind : all_controller_kinds)
    if (kind != ControllerKind::fuzzy && !u_jumps_with_s(kind))
      text += (text.empty() ? "" : ", ") + std::string(law_title(kind));
  return text;
}

ClaimCheck smooth_claim(const ClaimContext& x) {
  ClaimCheck smooth{.claim = "the output of the fuzzy variable structure controller is smooth, and has no obvious oscillation",
                    .measure = "chattering (total variation of u per second) relative to classic SMC's, nominal truth",
                    .threshold = 0.1};
  rate(x.r, smooth,
       [&](const ControllerStudy& c) { return ratio(summary_of(c, x.nominal).chattering, x.classic_nominal.chattering); });
  {
    const std::size_t sensed = case_index(x.r, JudgingCase::position_only);
    std::ostringstream f;
    f << judgement(smooth) << " Fuzzy SMC's u varies by " << num(x.fuzzy_nominal.chattering) << " V/s against classic SMC's "
      << num(x.classic_nominal.chattering) << " V/s. Whether the fuzzy rules are what makes it smooth shows beside the "
      << "other laws without sgn(S) in u (" << smooth_laws_text() << "). From an encoder and an observer "
      << "(position_only) fuzzy SMC's chattering is "
      << num(summary_of(x.fuzzy, sensed).chattering) << " V/s and classic SMC's "
      << num(summary_of(x.classic, sensed).chattering)
      << " V/s." << spread_sentence(x.spreads, &MonteCarloSpread::chattering_v_s, "chattering", "V/s")
      << matched_sentence(x.matched);
    smooth.finding = f.str();
  }
  return smooth;
}

ClaimCheck superposed_claim(const ClaimContext& x) {
  const double excursion = joint_excursion(x.r);
  ClaimCheck superposed{.claim = "the expectation and the actual angular displacement curves superpose nearly",
                        .measure = "max |e| over the legs relative to the largest joint excursion of the motion (" +
                                   num(excursion) + " rad), nominal case",
                        .threshold = 0.01};
  rate(x.r, superposed, [&](const ControllerStudy& c) { return ratio(summary_of(c, x.nominal).joint_max, excursion); });
  {
    std::ostringstream f;
    f << judgement(superposed) << " Fuzzy SMC's worst joint error is " << num(x.fuzzy_nominal.joint_max) << " rad ("
      << num(x.fuzzy_nominal.task_max) << " mm at the end point); classic SMC's is " << num(x.classic_nominal.joint_max)
      << " rad: ";
    if (std::isinf(x.fuzzy_nominal.joint_max) || std::isinf(x.classic_nominal.joint_max))
      f << "one of them diverged on the paper case.";
    else if (x.fuzzy_nominal.joint_max > x.classic_nominal.joint_max)
      f << "classic SMC is " << num(x.fuzzy_nominal.joint_max / x.classic_nominal.joint_max)
        << " times as accurate, and pays for it in chattering.";
    else
      f << "fuzzy SMC is " << num(x.classic_nominal.joint_max / x.fuzzy_nominal.joint_max)
        << " times as accurate as classic SMC.";
    f << spread_sentence(x.spreads, &MonteCarloSpread::max_error_rad, "max |e|", "rad");
    superposed.finding = f.str();
  }
  return superposed;
}

ClaimCheck rejection_claim(const ClaimContext& x) {
  const std::size_t doubled = case_index(x.r, JudgingCase::disturbance_x2);
  ClaimCheck rejection{.claim = "the anti-interference ability of the system is strong",
                       .measure = "max |e| with every disturbance component doubled relative to nominal (a loop whose "
                                  "error is proportional to d gives 2, one invariant to d gives 1)",
                       .threshold = 1.5};
  rate(x.r, rejection, [&](const ControllerStudy& c) {
    return ratio(summary_of(c, doubled).joint_max, summary_of(c, x.nominal).joint_max);
  });
  {
    std::ostringstream f;
    // The largest push the fuzzy term can give, at the edge of its universe, against the D / b0 a
    // switching term needs to dominate the nominal disturbance (matched through b0).
    const FuzzySmc law(x.r.model, x.fuzzy.gains.fuzzy);
    const double reach = std::abs(law.fuzzy_term(10.0 * 3.0 / x.fuzzy.gains.fuzzy.input_scale));
    const double needed = x.r.scenario.disturbance.bound() / x.r.model.b0;
    f << judgement(rejection) << " Fuzzy SMC's error grows from " << num(x.fuzzy_nominal.joint_max) << " to "
      << num(summary_of(x.fuzzy, doubled).joint_max) << " rad. Its fuzzy term reaches at most " << num(reach)
      << " V, against the D / b0 = " << num(needed) << " V a switching term needs to dominate the nominal disturbance"
      << (reach < needed ? ", so beyond it the law rejects d only through -k S, as a linear loop does." : ".")
      << " The switching gains of classic and boundary-layer SMC are designed for D, which twice d exceeds.";
    const ControllerStudy& paper = controller_named(x.r, "fuzzy_paper");
    const FuzzySmc paper_law(x.r.model, paper.gains.fuzzy);
    const double paper_reach = std::abs(paper_law.fuzzy_term(10.0 * 3.0 / paper.gains.fuzzy.input_scale));
    f << " Tuned as the paper means it (fuzzy_paper: its fuzzy term must reach D / b0 + epsilon = "
      << num(x.r.paper_fuzzy_reach_v) << " V; it reaches " << num(paper_reach) << " V), the ratio is "
      << num(ratio(summary_of(paper, doubled).joint_max, summary_of(paper, x.nominal).joint_max)) << ", at "
      << num(summary_of(paper, x.nominal).chattering) << " V/s of chattering on the nominal truth.";
    rejection.finding = f.str();
  }
  return rejection;
}

ClaimCheck insensitive_claim(const ClaimContext& x) {
  std::vector<std::size_t> plant_indices;
  for (JudgingCase c : {JudgingCase::inertia_half, JudgingCase::inertia_double, JudgingCase::friction_x3,
                        JudgingCase::amplifier_up, JudgingCase::amplifier_down})
    plant_indices.push_back(case_index(x.r, c));
  auto worst_of = [](const ControllerStudy& c, const std::vector<std::size_t>& indices) {
    double worst = 0.0;
    for (std::size_t i : indices) worst = std::max(worst, summary_of(c, i).joint_max);
    return worst;
  };
  const std::vector<std::size_t> model_indices = {case_index(x.r, JudgingCase::model_up),
                                                  case_index(x.r, JudgingCase::model_down)};
  ClaimCheck insensitive{.claim = "the change to the object's parameters is insensitive",
                         .measure = "worst max |e| over the truths with the object's parameters changed (inertia x0.5 "
                                    "and x2, friction x3, amplifier gain +-20 %) relative to the nominal truth",
                         .threshold = 1.5};
  rate(x.r, insensitive, [&](const ControllerStudy& c) { return ratio(worst_of(c, plant_indices), summary_of(c, x.nominal).joint_max); });
  {
    std::ostringstream f;
    f << judgement(insensitive) << " With the plant unchanged and the controllers' model off by +-20 % instead, the "
      << "ratio is " << num(ratio(worst_of(x.fuzzy, model_indices), x.fuzzy_nominal.joint_max)) << " for fuzzy SMC and "
      << num(ratio(worst_of(x.classic, model_indices), x.classic_nominal.joint_max))
      << " for classic SMC. A plant that differs from the model spoils the cancellation in u_eq, and what is left "
      << "acts on S like an extra disturbance that grows with the motion's acceleration."
      << spread_sentence(x.spreads, &MonteCarloSpread::max_error_rad, "max |e|", "rad");
    insensitive.finding = f.str();
  }
  return insensitive;
}

}  // namespace

std::vector<ClaimCheck> check_claims(const StudyResult& r) {
  if (r.cases.empty()) return {};
  // Every case the claims read is where its index says, or the study is a defect.
  for (JudgingCase c : all_judging_cases) (void)case_index(r, c);
  const ControllerStudy& fuzzy = controller_named(r, "fuzzy");
  const ControllerStudy& classic = controller_named(r, "classic");
  const std::size_t nominal = case_index(r, JudgingCase::nominal);
  const ClaimContext x{.r = r,
                       .fuzzy = fuzzy,
                       .classic = classic,
                       .spreads = monte_carlo_spreads(r),
                       .matched = matched_comparison(r),
                       .nominal = nominal,
                       .fuzzy_nominal = summary_of(fuzzy, nominal),
                       .classic_nominal = summary_of(classic, nominal)};
  return {smooth_claim(x), superposed_claim(x), rejection_claim(x), insensitive_claim(x)};
}

}  // namespace fsmc::study
