#include "fsmc/study/verdict.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "fsmc/core/sliding_mode.hpp"
#include "fsmc/study/summary.hpp"
#include "printed.hpp"

namespace fsmc::study {

namespace {

std::size_t case_index(const StudyResult& r, const std::string& name) {
  for (std::size_t i = 0; i < r.cases.size(); ++i)
    if (r.cases[i].name == name) return i;
  return 0;
}

const ControllerStudy* find(const StudyResult& r, ControllerKind kind) {
  for (const ControllerStudy& c : r.controllers)
    if (c.kind == kind) return &c;
  return nullptr;
}

//! The run's summary; a run that diverged has every measure infinite (it is as bad as it gets).
RunSummary summary_of(const ControllerStudy& c, std::size_t case_index) {
  if (const auto s = summarise(c.runs[case_index])) return *s;
  RunSummary infinite;
  for (const SummaryField& field : summary_fields()) infinite.*field.value = std::numeric_limits<double>::infinity();
  return infinite;
}

//! a / b, undefined (NaN) when the reference b diverged: nothing can be judged against it.
double ratio(double a, double b) { return std::isinf(b) ? std::numeric_limits<double>::quiet_NaN() : a / b; }

//! The largest change of any joint reference over the motion, rad, from any run that completed.
double joint_excursion(const StudyResult& r) {
  for (const ControllerStudy& c : r.controllers)
    for (const ControllerRun& run : c.runs) {
      if (run.failure) continue;
      double excursion = 0.0;
      for (const LegTrace& leg : run.trace.legs) {
        const auto [lo, hi] = std::minmax_element(leg.reference.begin(), leg.reference.end());
        excursion = std::max(excursion, *hi - *lo);
      }
      return excursion;
    }
  return std::numeric_limits<double>::quiet_NaN();
}

std::string num(double x) { return detail::printed(x, "%.3g"); }

using detail::name_of;

//! Fills ratios and the fuzzy ratio from `ratio_of(controller)`; lower is better.
template <typename F>
void rate(const StudyResult& r, ClaimCheck& check, F&& ratio_of) {
  for (const ControllerStudy& c : r.controllers) {
    const double value = ratio_of(c);
    check.ratios.emplace_back(name_of(c.kind), value);
    if (c.kind == ControllerKind::fuzzy) check.fuzzy_ratio = value;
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

}  // namespace

std::vector<ClaimCheck> check_claims(const StudyResult& r) {
  std::vector<ClaimCheck> checks;
  const ControllerStudy* fuzzy = find(r, ControllerKind::fuzzy);
  const ControllerStudy* classic = find(r, ControllerKind::classic);
  if (!fuzzy || !classic || r.cases.empty()) return checks;
  const std::size_t nominal = 0;
  const RunSummary fuzzy_nominal = summary_of(*fuzzy, nominal);
  const RunSummary classic_nominal = summary_of(*classic, nominal);

  ClaimCheck smooth{.claim = "the output of the fuzzy variable structure controller is smooth, and has no obvious oscillation",
                    .measure = "chattering (total variation of u per second) relative to classic SMC's, nominal case",
                    .threshold = 0.1};
  rate(r, smooth, [&](const ControllerStudy& c) { return ratio(summary_of(c, nominal).chattering, classic_nominal.chattering); });
  {
    const std::size_t sensed = case_index(r, "position_only");
    std::ostringstream f;
    f << judgement(smooth) << " Fuzzy SMC's u varies by " << num(fuzzy_nominal.chattering) << " V/s against classic SMC's "
      << num(classic_nominal.chattering) << " V/s. Whether the fuzzy rules are what makes it smooth shows beside the "
      << "other laws without sgn(S) in u (boundary layer, super-twisting, PID). From an encoder and an observer "
      << "(position_only) fuzzy SMC's chattering is "
      << num(summary_of(*fuzzy, sensed).chattering) << " V/s and classic SMC's " << num(summary_of(*classic, sensed).chattering)
      << " V/s.";
    smooth.finding = f.str();
  }

  const double excursion = joint_excursion(r);
  ClaimCheck superposed{.claim = "the expectation and the actual angular displacement curves superpose nearly",
                        .measure = "max |e| over the legs relative to the largest joint excursion of the motion (" +
                                   num(excursion) + " rad), nominal case",
                        .threshold = 0.01};
  rate(r, superposed, [&](const ControllerStudy& c) { return ratio(summary_of(c, nominal).joint_max, excursion); });
  {
    std::ostringstream f;
    f << judgement(superposed) << " Fuzzy SMC's worst joint error is " << num(fuzzy_nominal.joint_max) << " rad ("
      << num(fuzzy_nominal.task_max) << " mm at the end point); classic SMC's is " << num(classic_nominal.joint_max)
      << " rad: ";
    if (std::isinf(fuzzy_nominal.joint_max) || std::isinf(classic_nominal.joint_max))
      f << "one of them diverged on the paper case.";
    else if (fuzzy_nominal.joint_max > classic_nominal.joint_max)
      f << "classic SMC is " << num(fuzzy_nominal.joint_max / classic_nominal.joint_max)
        << " times as accurate, and pays for it in chattering.";
    else
      f << "fuzzy SMC is " << num(classic_nominal.joint_max / fuzzy_nominal.joint_max)
        << " times as accurate as classic SMC.";
    superposed.finding = f.str();
  }

  const std::size_t doubled = case_index(r, "disturbance_x2");
  ClaimCheck rejection{.claim = "the anti-interference ability of the system is strong",
                       .measure = "max |e| with every disturbance component doubled relative to nominal (a loop whose "
                                  "error is proportional to d gives 2, one invariant to d gives 1)",
                       .threshold = 1.5};
  rate(r, rejection, [&](const ControllerStudy& c) {
    return ratio(summary_of(c, doubled).joint_max, summary_of(c, nominal).joint_max);
  });
  {
    std::ostringstream f;
    // The largest push the fuzzy term can give, at the edge of its universe, against the D / b0 a
    // switching term needs to dominate the nominal disturbance (matched through b0).
    const FuzzySmc law(r.model, fuzzy->gains.fuzzy);
    const double reach = std::abs(law.fuzzy_term(10.0 * 3.0 / fuzzy->gains.fuzzy.input_scale));
    const double needed = r.scenario.disturbance.bound() / r.model.b0;
    f << judgement(rejection) << " Fuzzy SMC's error grows from " << num(fuzzy_nominal.joint_max) << " to "
      << num(summary_of(*fuzzy, doubled).joint_max) << " rad. Its fuzzy term reaches at most " << num(reach)
      << " V, against the D / b0 = " << num(needed) << " V a switching term needs to dominate the nominal disturbance"
      << (reach < needed ? ", so beyond it the law rejects d only through -k S, as a linear loop does." : ".")
      << " The switching gains of classic and boundary-layer SMC are designed for D, which twice d exceeds.";
    rejection.finding = f.str();
  }

  const std::size_t high = case_index(r, "model_+20");
  const std::size_t low = case_index(r, "model_-20");
  const std::size_t high40 = case_index(r, "model_+40");
  const std::size_t low40 = case_index(r, "model_-40");
  auto worst_of = [](const ControllerStudy& c, std::size_t a, std::size_t b) {
    return std::max(summary_of(c, a).joint_max, summary_of(c, b).joint_max);
  };
  ClaimCheck insensitive{.claim = "the change to the object's parameters is insensitive",
                         .measure = "worst max |e| with the controllers' model off by +-20 % relative to nominal",
                         .threshold = 1.5};
  rate(r, insensitive, [&](const ControllerStudy& c) { return ratio(worst_of(c, high, low), summary_of(c, nominal).joint_max); });
  {
    std::ostringstream f;
    f << judgement(insensitive) << " At +-40 % the ratio is " << num(ratio(worst_of(*fuzzy, high40, low40), fuzzy_nominal.joint_max))
      << " for fuzzy SMC and " << num(ratio(worst_of(*classic, high40, low40), classic_nominal.joint_max))
      << " for classic SMC. A wrong model spoils the cancellation in u_eq, and what is left acts on S like an extra "
      << "disturbance that grows with the motion's acceleration.";
    insensitive.finding = f.str();
  }

  for (ClaimCheck* check : {&smooth, &superposed, &rejection, &insensitive}) checks.push_back(std::move(*check));
  return checks;
}

}  // namespace fsmc::study
