#include "fsmc/study/verdict.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fsmc/study/summary.hpp"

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

//! The largest change of any joint reference over the motion, rad.
double joint_excursion(const StudyResult& r) {
  const Trace& t = r.controllers.front().runs.front().trace;
  double excursion = 0.0;
  for (const LegTrace& leg : t.legs) {
    const auto [lo, hi] = std::minmax_element(leg.reference.begin(), leg.reference.end());
    excursion = std::max(excursion, *hi - *lo);
  }
  return excursion;
}

std::string fixed(double x, int digits = 3) {
  std::ostringstream s;
  s.precision(digits);
  s << x;
  return s.str();
}

//! Fills ratios and the fuzzy ratio from `ratio_of(controller)`; lower is better.
template <typename F>
void rate(const StudyResult& r, ClaimCheck& check, F&& ratio_of) {
  for (const ControllerStudy& c : r.controllers) {
    const double value = ratio_of(c);
    check.ratios.emplace_back(std::string(to_string(c.kind)), value);
    if (c.kind == ControllerKind::fuzzy) check.fuzzy_ratio = value;
  }
  check.supported = check.fuzzy_ratio < check.threshold;
}

std::string best_of(const ClaimCheck& check) {
  const auto best = std::min_element(check.ratios.begin(), check.ratios.end(),
                                     [](const auto& a, const auto& b) { return a.second < b.second; });
  return best == check.ratios.end() ? "" : best->first + " (" + fixed(best->second) + ")";
}

}  // namespace

std::vector<ClaimCheck> check_claims(const StudyResult& r) {
  std::vector<ClaimCheck> checks;
  if (r.controllers.empty() || r.cases.empty()) return checks;
  const std::size_t nominal = 0;
  const ControllerStudy* classic = find(r, ControllerKind::classic);
  const double classic_chatter = classic ? summarise(classic->runs[nominal].metrics).chattering : 1.0;

  ClaimCheck smooth{.claim = "the output of the fuzzy variable structure controller is smooth, and has no obvious oscillation",
                    .measure = "chattering (total variation of u per second) relative to classic SMC, nominal case",
                    .threshold = 0.1};
  rate(r, smooth, [&](const ControllerStudy& c) { return summarise(c.runs[nominal].metrics).chattering / classic_chatter; });

  const double excursion = joint_excursion(r);
  ClaimCheck superposed{.claim = "the expectation and the actual angular displacement curves superpose nearly",
                        .measure = "max |e| over the legs relative to the largest joint excursion (" +
                                   fixed(excursion) + " rad), nominal case",
                        .threshold = 0.01};
  rate(r, superposed, [&](const ControllerStudy& c) { return summarise(c.runs[nominal].metrics).joint_max / excursion; });

  const std::size_t doubled = case_index(r, "disturbance_x2");
  ClaimCheck rejection{.claim = "the anti-interference ability of the system is strong",
                       .measure = "max |e| with every disturbance doubled relative to nominal (linear loop: 2, invariant: 1)",
                       .threshold = 1.5};
  rate(r, rejection, [&](const ControllerStudy& c) {
    return summarise(c.runs[doubled].metrics).joint_max / summarise(c.runs[nominal].metrics).joint_max;
  });

  ClaimCheck insensitive{.claim = "the change to the object's parameters is insensitive",
                         .measure = "worst max |e| with the controllers' model off by +-20 % relative to nominal",
                         .threshold = 1.5};
  const std::size_t high = case_index(r, "model_+20");
  const std::size_t low = case_index(r, "model_-20");
  rate(r, insensitive, [&](const ControllerStudy& c) {
    const double worst = std::max(summarise(c.runs[high].metrics).joint_max, summarise(c.runs[low].metrics).joint_max);
    return worst / summarise(c.runs[nominal].metrics).joint_max;
  });

  for (ClaimCheck* check : {&smooth, &superposed, &rejection, &insensitive}) {
    std::ostringstream f;
    f << "Fuzzy SMC: " << fixed(check->fuzzy_ratio) << " (threshold " << fixed(check->threshold) << "): "
      << (check->supported ? "supported" : "not supported") << ". Best: " << best_of(*check) << ".";
    check->finding = f.str();
    checks.push_back(std::move(*check));
  }
  return checks;
}

}  // namespace fsmc::study
