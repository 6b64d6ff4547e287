// results.json as detail::results_json() builds it (read back through dump and parse, as
// write_study writes it), checked against the StudyResult it is built from: every controller and
// every judging case of the result with the metrics the struct holds (the writer must not change
// a number), the summaries against summary.hpp's definition derived from the same metrics, the
// plant, budget and tuning as the struct has them, and the verdict entries against the
// ClaimChecks passed in (the study's own, and hand-made ones).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "fsmc/study/study.hpp"
#include "fsmc/study/verdict.hpp"
#include "quick_study.hpp"
#include "report_parts.hpp"

namespace fsmc::study {
namespace {

using nlohmann::json;
using test::quick_study;

//! results.json as the file holds it: the writer's JSON through its text.
json written(const StudyResult& r, const std::vector<ClaimCheck>& claims) {
  return json::parse(detail::results_json(r, claims).dump(2));
}

void expect_error_metrics(const json& j, const ErrorMetrics& m, const std::string& where) {
  EXPECT_EQ(j.at("iae").get<double>(), m.iae) << where;
  EXPECT_EQ(j.at("ise").get<double>(), m.ise) << where;
  EXPECT_EQ(j.at("itae").get<double>(), m.itae) << where;
  EXPECT_EQ(j.at("rms").get<double>(), m.rms) << where;
  EXPECT_EQ(j.at("max_abs_error").get<double>(), m.max_abs_error) << where;
}

TEST(ResultsJson, HoldsEveryControllersMetricsAsTheResultHasThem) {
  const StudyResult& r = quick_study();
  const json j = written(r, check_claims(r));
  ASSERT_TRUE(j.at("controllers").is_object());
  EXPECT_EQ(j["controllers"].size(), r.controllers.size());
  std::size_t completed = 0;
  for (const ControllerStudy& c : r.controllers)
    completed += static_cast<std::size_t>(std::count_if(c.runs.begin(), c.runs.end(), [](const ControllerRun& run) { return !run.failure; }));
  EXPECT_GT(completed, r.controllers.size() * r.cases.size() / 2) << "most runs complete: the metrics below are checked";
  for (const ControllerStudy& c : r.controllers) {
    ASSERT_TRUE(j["controllers"].contains(c.name)) << c.name;
    const json& controller = j["controllers"][c.name];
    EXPECT_EQ(controller.at("kind").get<std::string>(), std::string(to_string(c.kind))) << c.name;
    EXPECT_EQ(controller.at("gains_source").get<std::string>(), c.gains_source) << c.name;
    ASSERT_EQ(c.runs.size(), r.cases.size()) << c.name;
    for (std::size_t k = 0; k < r.cases.size(); ++k) {
      const std::string where = c.name + " on " + r.cases[k].name;
      ASSERT_TRUE(controller.at("cases").contains(r.cases[k].name)) << where;
      const json& run = controller["cases"][r.cases[k].name];
      const ControllerRun& expected = c.runs[k];
      if (expected.failure) {
        EXPECT_EQ(run.at("diverged").at("message").get<std::string>(), expected.failure->message) << where;
        continue;
      }
      const Metrics& m = expected.metrics;
      ASSERT_EQ(run.at("legs").size(), 3u) << where;
      for (std::size_t leg = 0; leg < 3; ++leg) {
        const json& l = run["legs"][leg];
        const std::string at = where + " leg " + std::to_string(leg + 1);
        EXPECT_EQ(l.at("leg").get<std::size_t>(), leg + 1) << at;
        expect_error_metrics(l, m.legs[leg].error, at);
        EXPECT_EQ(l.at("chattering").get<double>(), m.legs[leg].chattering) << at;
        EXPECT_EQ(l.at("energy").get<double>(), m.legs[leg].energy) << at;
        EXPECT_EQ(l.at("peak_u").get<double>(), m.legs[leg].peak_u) << at;
        EXPECT_EQ(l.at("saturated_fraction").get<double>(), m.legs[leg].saturated_fraction) << at;
      }
      expect_error_metrics(run.at("task_space_mm"), *m.task_mm, where + " task space");
      EXPECT_EQ(run.at("max_leg_mismatch_mm").get<double>(), m.max_leg_mismatch_mm) << where;
      EXPECT_EQ(run.at("unconverged_end_points").get<std::size_t>(), m.unconverged_end_points) << where;
      EXPECT_EQ(run.at("internal_torque_rms_n_m").get<double>(), m.internal_torque_rms_nm) << where;
      EXPECT_EQ(run.at("internal_joule_j").get<double>(), m.internal_joule_j) << where;
      // The summary: every field, each as summary.hpp defines it from these metrics.
      const RunSummary s = test::expected_summary(m);
      const json& summary = run.at("summary");
      EXPECT_EQ(summary.size(), test::expected_fields().size()) << where;
      for (const test::ExpectedField& field : test::expected_fields()) {
        ASSERT_TRUE(summary.contains(field.key)) << where << " " << field.key;
        EXPECT_DOUBLE_EQ(summary[field.key].get<double>(), s.*field.value) << where << " " << field.key;
      }
    }
  }
}

TEST(ResultsJson, NamesEveryJudgingCaseInItsOrderWithItsFamilyAndDescription) {
  const StudyResult& r = quick_study();
  const json j = written(r, check_claims(r));
  ASSERT_EQ(j.at("cases").size(), all_judging_cases.size());
  ASSERT_EQ(r.cases.size(), all_judging_cases.size());
  std::set<std::string> names;
  for (JudgingCase c : all_judging_cases) {
    const json& entry = j["cases"][index_of(c)];
    const std::string name(to_string(c));
    EXPECT_EQ(entry.at("name").get<std::string>(), name);
    EXPECT_EQ(entry.at("family").get<std::string>(), std::string(to_string(r.cases[index_of(c)].family))) << name;
    EXPECT_EQ(entry.at("description").get<std::string>(), r.cases[index_of(c)].description) << name;
    names.insert(name);
  }
  // Every controller is judged on exactly these cases, by the same names.
  for (const ControllerStudy& c : r.controllers) {
    std::set<std::string> judged;
    for (const auto& item : j.at("controllers").at(c.name).at("cases").items()) judged.insert(item.key());
    EXPECT_EQ(judged, names) << c.name;
  }
  // The tuner's cases, by name and description, none of them a judging case.
  ASSERT_EQ(j.at("tuning_cases").size(), r.tuning_cases.size());
  for (std::size_t i = 0; i < r.tuning_cases.size(); ++i) {
    EXPECT_EQ(j["tuning_cases"][i].at("name").get<std::string>(), r.tuning_cases[i].first);
    EXPECT_EQ(j["tuning_cases"][i].at("description").get<std::string>(), r.tuning_cases[i].second);
    EXPECT_FALSE(names.contains(r.tuning_cases[i].first)) << r.tuning_cases[i].first;
  }
}

TEST(ResultsJson, HoldsThePlantTheBudgetAndEachControllersTuningAndFrontsAsTheResultHasThem) {
  const StudyResult& r = quick_study();
  const json j = written(r, check_claims(r));
  EXPECT_EQ(j.at("scenario").get<std::string>(), r.scenario.name);
  EXPECT_EQ(j.at("seed").get<std::uint64_t>(), r.seed);
  EXPECT_EQ(j.at("truth").get<std::string>(), std::string(to_string(r.scenario.truth.kind)));
  EXPECT_EQ(j.at("budget").at("tuning_evaluations").get<int>(), r.budget.tuning);
  EXPECT_EQ(j["budget"].at("pareto_evaluations_per_point").get<int>(), r.budget.pareto);
  EXPECT_EQ(j["budget"].at("pareto_points").get<int>(), r.budget.pareto_points);
  EXPECT_EQ(r.budget.tuning, 20) << "the budget the test asked for";
  EXPECT_EQ(j.at("paper_fuzzy_reach_v").get<double>(), r.paper_fuzzy_reach_v);
  ASSERT_TRUE(r.yardstick);
  EXPECT_EQ(j.at("yardstick").at("controller").get<std::string>(), r.yardstick->controller);
  EXPECT_EQ(j["yardstick"].at("error_reference").get<double>(), r.yardstick->error);
  EXPECT_EQ(j["yardstick"].at("chatter_reference_v_s").get<double>(), r.yardstick->chattering);

  const json& model = j.at("plant").at("controllers_model");
  EXPECT_EQ(model.at("a0").get<double>(), r.model.a0);
  EXPECT_EQ(model.at("a1").get<double>(), r.model.a1);
  EXPECT_EQ(model.at("a2").get<double>(), r.model.a2);
  EXPECT_EQ(model.at("b0").get<double>(), r.model.b0);
  const json& formula = j["plant"].at("formula");
  EXPECT_EQ(formula.at("b0").get<double>(), r.identification.formula.b0);
  EXPECT_EQ(j["plant"].at("controllers_model_source").get<std::string>(), r.identification.model_source);
  EXPECT_EQ(j["plant"].at("encoder_quantum_rad").get<double>(), r.identification.encoder_quantum_rad);
  ASSERT_EQ(j["plant"].at("records").size(), r.identification.records.size());
  for (const ExperimentRecord& rec : r.identification.records) {
    const json& record = j["plant"]["records"].at(std::string(to_string(rec.experiment)));
    EXPECT_EQ(record.at("input").get<std::string>(), rec.input);
    EXPECT_EQ(record.at("samples").get<std::size_t>(), rec.data.size());
  }
  for (const PlantFit& fit : r.identification.fits) {
    const json& f = j["plant"]["fits"].at(std::string(to_string(fit.experiment)));
    ASSERT_EQ(f.at("converged").get<bool>(), fit.result.converged());
    if (!fit.result.converged()) continue;
    EXPECT_EQ(f.at("plant").at("b0").get<double>(), fit.result.plant().b0);
    EXPECT_EQ(f.at("fit_percent").get<double>(), fit.result.fit_percent);
    EXPECT_EQ(f.at("validation_fit_percent").get<double>(), fit.validation_fit_percent);
    for (const auto& c : fit.result.coefficients) EXPECT_EQ(f.at("standard_errors").at(c.name).get<double>(), c.standard_error);
  }
  EXPECT_EQ(j.at("monte_carlo").at("truths").get<std::size_t>(), r.monte_carlo_cases.size());

  for (const ControllerStudy& c : r.controllers) {
    const json& controller = j["controllers"][c.name];
    ASSERT_EQ(controller.contains("tuning"), c.tuning.has_value()) << c.name;
    if (c.tuning) {
      const json& t = controller["tuning"];
      EXPECT_EQ(t.at("evaluations").get<int>(), c.tuning->search_result.evaluations) << c.name;
      EXPECT_EQ(t.at("start_cost").get<double>(), c.tuning->start.cost) << c.name;
      EXPECT_EQ(t.at("best_cost").get<double>(), c.tuning->best.cost) << c.name;
      ASSERT_EQ(t.at("parameters").size(), c.tuning->parameters.size()) << c.name;
      for (std::size_t i = 0; i < c.tuning->parameters.size(); ++i)
        EXPECT_EQ(t["parameters"].at(c.tuning->parameters[i].name).get<double>(), c.tuning->best_values[i])
            << c.name << " " << c.tuning->parameters[i].name;
    }
    ASSERT_EQ(controller.contains("pareto"), c.pareto.has_value()) << c.name;
    if (c.pareto) {
      EXPECT_EQ(controller["pareto"].at("error").get<std::vector<double>>(), c.pareto->error) << c.name;
      EXPECT_EQ(controller["pareto"].at("chattering_v_s").get<std::vector<double>>(), c.pareto->chattering) << c.name;
    }
    ASSERT_EQ(controller.contains("held_out_front") ? controller["held_out_front"].size() : 0u, c.held_out_front.size())
        << c.name;
    for (std::size_t i = 0; i < c.held_out_front.size(); ++i) {
      const json& p = controller["held_out_front"][i];
      const HeldOutPoint& e = c.held_out_front[i];
      EXPECT_EQ(p.at("diverged").get<bool>(), e.diverged) << c.name << " point " << i;
      EXPECT_EQ(p.at("iae_rad_s").get<double>(), e.iae) << c.name << " point " << i;
      EXPECT_EQ(p.at("chattering_v_s").get<double>(), e.chattering) << c.name << " point " << i;
      EXPECT_EQ(p.at("max_abs_error_doubled_d_rad").get<double>(), e.max_error_doubled_d) << c.name << " point " << i;
      EXPECT_EQ(p.at("chattering_doubled_d_v_s").get<double>(), e.chattering_doubled_d) << c.name << " point " << i;
    }
  }
}

void expect_verdict(const json& verdict, const std::vector<ClaimCheck>& claims) {
  ASSERT_EQ(verdict.size(), claims.size());
  for (std::size_t i = 0; i < claims.size(); ++i) {
    const json& v = verdict[i];
    const ClaimCheck& c = claims[i];
    EXPECT_EQ(v.at("claim").get<std::string>(), c.claim) << i;
    EXPECT_EQ(v.at("measure").get<std::string>(), c.measure) << c.claim;
    EXPECT_EQ(v.at("fuzzy_ratio").get<double>(), c.fuzzy_ratio) << c.claim;
    EXPECT_EQ(v.at("threshold").get<double>(), c.threshold) << c.claim;
    EXPECT_EQ(v.at("supported").get<bool>(), c.supported) << c.claim;
    EXPECT_EQ(v.at("finding").get<std::string>(), c.finding) << c.claim;
    std::map<std::string, double> ratios;
    for (const auto& [name, ratio] : c.ratios) ratios[name] = ratio;
    EXPECT_EQ(v.at("ratios").get<decltype(ratios)>(), ratios) << c.claim;
  }
}

TEST(ResultsJson, VerdictEntriesAreTheStudysClaimChecksInTheirOrder) {
  const StudyResult& r = quick_study();
  const std::vector<ClaimCheck> claims = check_claims(r);
  ASSERT_FALSE(claims.empty());
  expect_verdict(written(r, claims).at("verdict"), claims);
}

TEST(ResultsJson, VerdictEntriesAreWhateverClaimChecksArePassedIn) {
  const StudyResult& r = quick_study();
  const std::vector<ClaimCheck> claims = {
      {.claim = "first claim",
       .measure = "a measure",
       .fuzzy_ratio = 0.25,
       .threshold = 0.5,
       .supported = true,
       .ratios = {{"fuzzy", 0.25}, {"classic", 1.0}},
       .finding = "fuzzy is below"},
      {.claim = "second claim",
       .measure = "another measure",
       .fuzzy_ratio = 3.5,
       .threshold = 1.5,
       .supported = false,
       .ratios = {{"pid", 0.125}},
       .finding = "fuzzy is above"}};
  expect_verdict(written(r, claims).at("verdict"), claims);
  EXPECT_FALSE(written(r, {}).contains("verdict")) << "no claim, no verdict";
}

TEST(ResultsJson, StaysValidJsonWhenAClaimCannotBeJudged) {
  // A ratio that cannot be formed is NaN (verdict.hpp); JSON has no NaN, and the file must parse.
  const StudyResult& r = quick_study();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<ClaimCheck> claims = {{.claim = "unjudged",
                                           .measure = "m",
                                           .fuzzy_ratio = nan,
                                           .threshold = 1.5,
                                           .supported = false,
                                           .ratios = {{"fuzzy", nan}, {"classic", 2.0}},
                                           .finding = "the reference diverged"}};
  const json j = written(r, claims);
  const json& v = j.at("verdict").at(0);
  EXPECT_TRUE(v.at("fuzzy_ratio").is_null());
  EXPECT_TRUE(v.at("ratios").at("fuzzy").is_null());
  EXPECT_EQ(v.at("ratios").at("classic").get<double>(), 2.0);
  EXPECT_EQ(v.at("claim").get<std::string>(), "unjudged");
}

TEST(ResultsJson, WritesADivergedRunAsItsFailureAndNoMetrics) {
  StudyResult r = quick_study();
  const std::size_t k = index_of(JudgingCase::disturbance_x2);
  ControllerRun& run = r.controllers.at(1).runs.at(k);
  run.failure = RunFailure{.time_s = 1.25, .leg = 2, .message = "the state left every bound"};
  const json j = written(r, check_claims(r));
  const json& written_run = j["controllers"][r.controllers[1].name]["cases"][r.cases[k].name];
  EXPECT_EQ(written_run, json::parse(R"({"diverged": {"time_s": 1.25, "leg": 2, "message": "the state left every bound"}})"));
  // The other controllers' same case is untouched.
  const ControllerStudy& other = r.controllers.at(0);
  if (!other.runs[k].failure) {
    EXPECT_EQ(j["controllers"][other.name]["cases"][r.cases[k].name].at("task_space_mm").at("iae").get<double>(),
              other.runs[k].metrics.task_mm->iae);
  }
}

}  // namespace
}  // namespace fsmc::study
