#include <gmock/gmock.h>

#include <limits>
#include <gtest/gtest.h>

#include <cmath>

#include "support/enum_table_checks.hpp"
#include "fsmc/core/errors.hpp"
#include "fsmc/tuning/objective.hpp"
#include "fsmc/tuning/parameters.hpp"
#include "support/input_error.hpp"
#include "tuning_fixture.hpp"

namespace fsmc::tuning {
namespace {

using ::testing::HasSubstr;

double mean_over_legs(const Metrics& m, double (*f)(const LegMetrics&)) {
  return (f(m.legs[0]) + f(m.legs[1]) + f(m.legs[2])) / 3.0;
}

TEST(Objective, TheStartingGainsCostExactlyTheSumOfTheWeights) {
  const auto cases = test::short_case();
  Objective objective(ControllerKind::fuzzy, cases, cases[0].scenario.gains, {.error_weight = 2.0, .chatter_weight = 0.5});
  const Evaluation e = objective.evaluate(cases[0].scenario.gains);
  EXPECT_EQ(e.error_ratio, 1.0);
  EXPECT_EQ(e.chatter_ratio, 1.0);
  EXPECT_EQ(e.cost, 2.5);
  EXPECT_EQ(e.penalty, 0.0);
  EXPECT_TRUE(e.feasible);
  EXPECT_TRUE(e.constraints.empty());
}

TEST(Objective, GivenReferencesReplaceTheStartingGainsOwn) {
  const auto cases = test::short_case();
  const ControllerGains& start = cases[0].scenario.gains;
  Objective own(ControllerKind::fuzzy, cases, start, {.chatter_weight = 0.5});
  const double e = own.error_reference(), c = own.chatter_reference();
  Objective given(ControllerKind::fuzzy, cases, start,
                  {.chatter_weight = 0.5, .error_reference = 4.0 * e, .chatter_reference = 0.5 * c});
  EXPECT_EQ(given.error_reference(), 4.0 * e);
  EXPECT_EQ(given.chatter_reference(), 0.5 * c);
  const Evaluation at_start = given.evaluate(start);
  EXPECT_DOUBLE_EQ(at_start.error_ratio, 0.25);
  EXPECT_DOUBLE_EQ(at_start.chatter_ratio, 2.0);
  EXPECT_DOUBLE_EQ(at_start.cost, 0.25 + 0.5 * 2.0);
  EXPECT_THAT(test::input_error_of([&] { Objective(ControllerKind::fuzzy, cases, start, {.error_reference = 0.0}); }),
              HasSubstr("error_reference must be finite and > 0"));
  EXPECT_THAT(
      test::input_error_of([&] { Objective(ControllerKind::fuzzy, cases, start, {.chatter_reference = NAN}); }),
      HasSubstr("chatter_reference must be finite and > 0"));
}

TEST(ReferenceMeasures, AreTheReferencesAnObjectiveTakesFromTheGainsOnItsFirstCase) {
  const auto cases = test::short_case();
  const ControllerGains& start = cases[0].scenario.gains;
  const Objective own(ControllerKind::classic, cases, start, {.measure = ErrorMeasure::itae});
  // Given references are ignored: the measures are the gains' own.
  const ReferenceMeasures m = reference_measures(ControllerKind::classic, cases[0], start,
                                                 {.measure = ErrorMeasure::itae, .error_reference = 1.0});
  EXPECT_EQ(m.error, own.error_reference());
  EXPECT_EQ(m.chattering, own.chatter_reference());
  EXPECT_GT(m.error, 0.0);
  EXPECT_GT(m.chattering, 0.0);
  // The measure chosen is the one measured.
  const ReferenceMeasures iae = reference_measures(ControllerKind::classic, cases[0], start);
  EXPECT_NE(iae.error, m.error);
  EXPECT_EQ(iae.chattering, m.chattering);
}

TEST(Objective, MeasuresWhatCoreReportsForTheSameGains) {
  const auto cases = test::short_case();
  const Scenario& s = cases[0].scenario;
  ControllerGains other = s.gains;
  other.classic.k = 0.35;
  other.classic.surface.c1 = 300.0;
  Scenario changed = s;
  changed.gains = other;
  const RunResult start = run(s, ControllerKind::classic);
  const RunResult expected = run(changed, ControllerKind::classic);

  for (ErrorMeasure measure :
       {ErrorMeasure::iae, ErrorMeasure::ise, ErrorMeasure::itae, ErrorMeasure::rms, ErrorMeasure::max_abs_error}) {
    Objective objective(ControllerKind::classic, cases, s.gains, {.measure = measure, .chatter_weight = 0.25});
    const Metrics& m = expected.metrics;
    double e = 0.0, e_ref = 0.0;
    switch (measure) {
      case ErrorMeasure::iae: e = mean_over_legs(m, [](const LegMetrics& l) { return l.error.iae; }); break;
      case ErrorMeasure::ise: e = mean_over_legs(m, [](const LegMetrics& l) { return l.error.ise; }); break;
      case ErrorMeasure::itae: e = mean_over_legs(m, [](const LegMetrics& l) { return l.error.itae; }); break;
      case ErrorMeasure::rms:
        e = std::sqrt(mean_over_legs(m, [](const LegMetrics& l) { return l.error.rms * l.error.rms; }));
        break;
      case ErrorMeasure::max_abs_error:
        e = std::max({m.legs[0].error.max_abs_error, m.legs[1].error.max_abs_error, m.legs[2].error.max_abs_error});
        break;
    }
    const Evaluation start_e = objective.evaluate(s.gains);
    e_ref = start_e.cases[0].error;
    const Evaluation ev = objective.evaluate(other);
    const CaseCost& c = ev.cases[0];
    EXPECT_DOUBLE_EQ(c.error, e) << to_string(measure);
    EXPECT_EQ(objective.error_reference(), e_ref);
    EXPECT_DOUBLE_EQ(c.chattering, mean_over_legs(m, [](const LegMetrics& l) { return l.chattering; }));
    // The same three values summed in another order: equal to rounding.
    EXPECT_DOUBLE_EQ(objective.chatter_reference(),
              mean_over_legs(start.metrics, [](const LegMetrics& l) { return l.chattering; }));
    EXPECT_DOUBLE_EQ(ev.cost, c.error / e_ref + 0.25 * c.chattering / objective.chatter_reference() +
                                   10.0 * c.saturated_fraction);
    EXPECT_EQ(ev.max_abs_error,
              std::max({m.legs[0].error.max_abs_error, m.legs[1].error.max_abs_error, m.legs[2].error.max_abs_error}));
    EXPECT_EQ(ev.peak_u, std::max({m.legs[0].peak_u, m.legs[1].peak_u, m.legs[2].peak_u}));
  }
}

// On independent axes the tuner measures each axis as `run` does on the reduced truth: the
// mean iae and chattering over the axes, to the bit. Task space needs an end point they lack.
TEST(Objective, OnIndependentAxesMeasuresWhatCoreReports) {
  Scenario s = test::short_scenario();
  s.mechanism = AxesSpec{.count = 2};
  s.motion = JointMotion{.start = {0.0, 0.1}, .end = {0.02, 0.05}, .duration_s = 0.5, .rest_before_s = 0.1,
                         .rest_after_s = 0.1};
  s.truth = TruthSpec{};
  s.truth.extras.assign(2, MotorExtras{});
  const std::vector<TuningCase> cases = {{.scenario = s}};
  Objective objective(ControllerKind::classic, cases, s.gains, {.chatter_weight = 0.5});
  const Evaluation e = objective.evaluate(s.gains);
  const RunResult r = run(s, ControllerKind::classic);
  ASSERT_EQ(r.metrics.legs.size(), 2u);
  EXPECT_EQ(e.error, (r.metrics.legs[0].error.iae + r.metrics.legs[1].error.iae) / 2.0);
  EXPECT_EQ(e.chattering, (r.metrics.legs[0].chattering + r.metrics.legs[1].chattering) / 2.0);
  EXPECT_THAT(test::input_error_of([&] { Objective(ControllerKind::classic, cases, s.gains, {.space = ErrorSpace::task}); }),
              HasSubstr("the task-space error needs an end point; the axes mechanism has none"));
}

TEST(Objective, TaskSpaceMeasuresTheEndPointErrorInMillimetres) {
  const auto cases = test::short_case();
  Objective objective(ControllerKind::fuzzy, cases, cases[0].scenario.gains,
                      {.measure = ErrorMeasure::itae, .space = ErrorSpace::task});
  const RunResult expected = run(cases[0].scenario, ControllerKind::fuzzy);
  EXPECT_EQ(objective.error_reference(), expected.metrics.task_mm->itae);
  const Evaluation e = objective.evaluate(cases[0].scenario.gains);
  EXPECT_EQ(e.max_abs_error, expected.metrics.task_mm->max_abs_error);
}

TEST(Objective, SaturationIsPenalisedByItsShareOfTheRun) {
  auto cases = test::short_case();
  cases[0].scenario.simulation.u_max_v = 3.0;  // the move needs up to ~3.7 V
  Objective objective(ControllerKind::boundary, cases, cases[0].scenario.gains, {.saturation_weight = 7.0});
  const Evaluation e = objective.evaluate(cases[0].scenario.gains);
  const RunResult r = run(cases[0].scenario, ControllerKind::boundary);
  const double share = mean_over_legs(r.metrics, [](const LegMetrics& l) { return l.saturated_fraction; });
  ASSERT_GT(share, 0.0);
  EXPECT_DOUBLE_EQ(e.penalty, 7.0 * share);
  EXPECT_DOUBLE_EQ(e.cost, 1.1 + 7.0 * share);
}

TEST(Objective, ADivergentRunCostsAFiniteAmountThatGrowsTheEarlierItDiverges) {
  auto cases = test::short_case();
  cases[0].scenario.simulation.u_max_v = std::numeric_limits<double>::infinity();
  Objective objective(ControllerKind::classic, cases, cases[0].scenario.gains,
                      {.divergence_cost = 500.0, .max_error = 1e-3, .max_u_v = 20.0});
  const double duration = 1.3;
  double previous_time = 0.0;
  for (double k : {0.8, 1.5, 5.0}) {
    ControllerGains g = cases[0].scenario.gains;
    g.classic.k = k;
    const Evaluation e = objective.evaluate(g);
    ASSERT_TRUE(e.diverged) << k;
    const CaseCost& c = e.cases[0];
    EXPECT_THAT(c.divergence, HasSubstr("diverged at t = "));
    EXPECT_DOUBLE_EQ(e.cost, 500.0 * (2.0 - c.diverged_at_s / duration));
    EXPECT_GE(e.cost, 500.0);
    EXPECT_LE(e.cost, 1000.0);
    EXPECT_FALSE(e.feasible);
    ASSERT_EQ(e.constraints.size(), 2u);
    for (double g_value : e.constraints) {
      EXPECT_TRUE(std::isfinite(g_value));
      EXPECT_GT(g_value, 1.0);
    }
    // A larger gain diverges sooner.
    if (previous_time > 0.0) {
      EXPECT_LE(c.diverged_at_s, previous_time);
    }
    previous_time = c.diverged_at_s;
  }
  // Gains the law rejects (c0 <= 0 can only come from outside the tuner) cost as a divergence at 0.
  ControllerGains bad = cases[0].scenario.gains;
  bad.classic.surface.c0 = -1.0;
  const Evaluation e = objective.evaluate(bad);
  EXPECT_TRUE(e.diverged);
  EXPECT_EQ(e.cost, 1000.0);
  EXPECT_THAT(e.cases[0].divergence, HasSubstr("the gains are not valid"));
}

TEST(Objective, HardGoalsAreRelativeViolations) {
  const auto cases = test::short_case();
  Objective probe(ControllerKind::fuzzy, cases, cases[0].scenario.gains);
  const Evaluation start = probe.evaluate(cases[0].scenario.gains);
  const double e_max = 0.5 * start.max_abs_error;
  const double u_max = 2.0 * start.peak_u;
  Objective objective(ControllerKind::fuzzy, cases, cases[0].scenario.gains, {.max_error = e_max, .max_u_v = u_max});
  const Evaluation e = objective.evaluate(cases[0].scenario.gains);
  ASSERT_EQ(e.constraints.size(), 2u);
  EXPECT_DOUBLE_EQ(e.constraints[0], 1.0);  // twice the goal
  EXPECT_DOUBLE_EQ(e.constraints[1], -0.5);
  EXPECT_FALSE(e.feasible);
}

TEST(Objective, AggregatesTheCasesAsTheirMeanOrTheirWorst) {
  const auto cases = robust_cases(test::short_scenario());
  ControllerGains g = cases[0].scenario.gains;
  g.boundary.k = 0.3;
  Objective mean(ControllerKind::boundary, cases, cases[0].scenario.gains, {.aggregation = Aggregation::mean});
  Objective worst(ControllerKind::boundary, cases, cases[0].scenario.gains, {.aggregation = Aggregation::worst});
  const Evaluation m = mean.evaluate(g);
  const Evaluation w = worst.evaluate(g);
  ASSERT_EQ(m.cases.size(), 5u);
  double sum = 0.0, highest = 0.0;
  for (const CaseCost& c : m.cases) {
    sum += c.cost / 5.0;
    highest = std::max(highest, c.cost);
  }
  EXPECT_EQ(m.cost, sum);
  EXPECT_EQ(w.cost, highest);
  EXPECT_GT(w.cost, m.cost);
  // Each case is measured against the first case's references: the disturbed one tracks worse.
  EXPECT_GT(m.cases[3].error_ratio, m.cases[0].error_ratio);
}

TEST(Objective, AnyThreadCountGivesTheSameEvaluationBitForBit) {
  // In both spaces: in joint space every thread simulates into its own trace, whichever legs it
  // takes; in task space each leg keeps its trace for the case's end-point error.
  const auto cases = robust_cases(test::short_scenario());
  for (const ErrorSpace space : {ErrorSpace::task, ErrorSpace::joint}) {
    Objective serial(ControllerKind::fuzzy, cases, cases[0].scenario.gains, {.space = space, .threads = 1});
    Objective two(ControllerKind::fuzzy, cases, cases[0].scenario.gains, {.space = space, .threads = 2});
    Objective many(ControllerKind::fuzzy, cases, cases[0].scenario.gains, {.space = space, .threads = 7});
    EXPECT_EQ(serial.threads(), 1);
    EXPECT_EQ(many.threads(), 7);
    std::vector<ControllerGains> trials(3, cases[0].scenario.gains);
    trials[1].fuzzy.k = 0.3;
    trials[1].fuzzy.input_scale = 3.0;
    trials[2].fuzzy.k = 0.95;  // diverges on some cases
    for (const ControllerGains& g : trials) {
      const Evaluation a = serial.evaluate(g), b = two.evaluate(g), c = many.evaluate(g);
      for (const Evaluation* x : {&b, &c}) {
        EXPECT_EQ(x->cost, a.cost);
        EXPECT_EQ(x->error_term, a.error_term);
        EXPECT_EQ(x->chatter_term, a.chatter_term);
        EXPECT_EQ(x->max_abs_error, a.max_abs_error);
        EXPECT_EQ(x->peak_u, a.peak_u);
        EXPECT_EQ(x->diverged, a.diverged);
        for (std::size_t i = 0; i < a.cases.size(); ++i) {
          EXPECT_EQ(x->cases[i].error, a.cases[i].error);
          EXPECT_EQ(x->cases[i].chattering, a.cases[i].chattering);
          EXPECT_EQ(x->cases[i].saturated_fraction, a.cases[i].saturated_fraction);
          EXPECT_EQ(x->cases[i].diverged_at_s, a.cases[i].diverged_at_s);
          EXPECT_EQ(x->cases[i].divergence, a.cases[i].divergence);
        }
      }
    }
  }
}

TEST(Objective, NewWeightsRescaleTheTermsOnly) {
  const auto cases = test::short_case();
  Objective objective(ControllerKind::pid, cases, cases[0].scenario.gains);
  ControllerGains g = cases[0].scenario.gains;
  g.pid.kp = 4000.0;
  const Evaluation before = objective.evaluate(g);
  objective.set_weights(3.0, 0.0);
  const Evaluation after = objective.evaluate(g);
  EXPECT_EQ(after.error_ratio, before.error_ratio);
  EXPECT_EQ(after.error_term, 3.0 * before.error_ratio);
  EXPECT_EQ(after.chatter_term, 0.0);
  EXPECT_THAT(test::input_error_of([&] { objective.set_weights(-1.0, 1.0); }), HasSubstr("error_weight must be finite and >= 0, got -1"));
}

TEST(ParseMeasureAndAggregation, NamesRoundTripAndABadOneNamesTheFieldAndTheWords) {
  test::check_enum_table<ErrorMeasure>();
  test::check_enum_table<Aggregation>();
  test::check_enum_table<ErrorSpace>();
  test::check_enum_table<ParameterScale>();  // parameters.hpp
  EXPECT_EQ(test::input_error_of([] { (void)parse_enum<ErrorMeasure>("mse", "--measure"); }),
            "--measure: expected iae, ise, itae, rms or max_abs_error, got 'mse'");
  EXPECT_EQ(test::input_error_of([] { (void)parse_enum<Aggregation>("median", "--aggregate"); }),
            "--aggregate: expected mean or worst, got 'median'");
}

TEST(ParseWeights, SetsTheNamedWeightsAndRejectsTheRestInOneLine) {
  ObjectiveOptions o;
  parse_weights("chatter=0.25,error=2", o, "--weights");
  EXPECT_EQ(o.error_weight, 2.0);
  EXPECT_EQ(o.chatter_weight, 0.25);
  EXPECT_EQ(o.saturation_weight, 10.0);
  parse_weights("saturation=0", o, "--weights");
  EXPECT_EQ(o.saturation_weight, 0.0);
  EXPECT_THAT(test::input_error_of([&] { parse_weights("error=1,chatter=-0.1", o, "--weights"); }),
              HasSubstr("--weights error=1,chatter=-0.1: the chatter weight must be finite and >= 0, got -0.1"));
  EXPECT_THAT(test::input_error_of([&] { parse_weights("error=1,noise=1", o, "--weights"); }),
              HasSubstr("unknown weight 'noise'"));
  EXPECT_THAT(test::input_error_of([&] { parse_weights("error", o, "-w"); }), HasSubstr("-w error: expected NAME=NUMBER"));
  EXPECT_THAT(test::input_error_of([&] { parse_weights("error=1x", o, "-w"); }), HasSubstr("got 'error=1x'"));
  EXPECT_THAT(test::input_error_of([&] { parse_weights("error=inf", o, "-w"); }), HasSubstr("finite and >= 0"));
  EXPECT_THAT(test::input_error_of([&] { parse_weights("", o, "--weights"); }), HasSubstr("got nothing"));
}

// Issue 20: error=1e308,chatter=1e308 overflowed every cost to infinity, read as a divergence.
// The rule: a stable case ten times worse than the yardstick (ratios 10) costs less than the
// cheapest divergent one, so the weights' sum may be at most a tenth of the divergence cost.
TEST(Objective, WeightsWhoseStableCostCouldReachADivergencesAreRefused) {
  ObjectiveOptions o;
  o.error_weight = 50.0;
  o.chatter_weight = 40.0;
  o.saturation_weight = 10.0;  // sum 100 = divergence_cost / 10: the edge, accepted
  EXPECT_NO_THROW(validate(o));
  o.chatter_weight = 40.5;
  EXPECT_THAT(test::input_error_of([&] { validate(o); }), HasSubstr("sum to more than 100, a tenth of the divergence cost"));
  o.divergence_cost = 1e4;  // the rule follows the divergence cost
  EXPECT_NO_THROW(validate(o));
  o.error_weight = o.chatter_weight = 1e308;
  EXPECT_THAT(test::input_error_of([&] { validate(o); }), HasSubstr("error=1e+308, chatter=1e+308"));
  o.error_weight = std::numeric_limits<double>::max();
  o.chatter_weight = std::numeric_limits<double>::max();  // the sum overflows to inf: refused, not passed
  EXPECT_THROW(validate(o), InputError);
}

TEST(Objective, RejectsWhatCannotBeTuned) {
  const auto cases = test::short_case();
  const ControllerGains& g = cases[0].scenario.gains;
  auto error = [&](ObjectiveOptions o) {
    return test::input_error_of([&] { (void)Objective(ControllerKind::fuzzy, cases, g, o); });
  };
  EXPECT_THAT(error({.error_weight = -1.0}), HasSubstr("error_weight must be finite and >= 0, got -1"));
  EXPECT_THAT(error({.chatter_weight = std::nan("")}), HasSubstr("chatter_weight must be finite and >= 0, got nan"));
  EXPECT_THAT(error({.saturation_weight = -2.0}), HasSubstr("saturation_weight must be finite and >= 0, got -2"));
  EXPECT_THAT(error({.divergence_cost = 0.0}), HasSubstr("divergence_cost must be finite and > 0, got 0"));
  EXPECT_THAT(error({.max_error = 0.0}), HasSubstr("max_error must be finite and > 0, got 0"));
  EXPECT_THAT(error({.max_u_v = -1.0}), HasSubstr("max_u_v must be finite and > 0, got -1"));
  EXPECT_THAT(error({.threads = -1}), HasSubstr("threads must be >= 0, got -1"));
  EXPECT_THAT(error({.error_weight = 0.0, .chatter_weight = 0.0}), HasSubstr("nothing to minimise"));
  EXPECT_THAT(test::input_error_of([&] { (void)Objective(ControllerKind::fuzzy, {}, g); }), HasSubstr("empty"));

  auto diverging = cases;
  diverging[0].scenario.simulation.u_max_v = std::numeric_limits<double>::infinity();
  ControllerGains wild = g;
  wild.fuzzy.k = 5.0;
  EXPECT_THAT(test::input_error_of([&] { (void)Objective(ControllerKind::fuzzy, diverging, wild); }),
              HasSubstr("the starting gains fail on case 'nominal' (leg 1 diverged at t = "));
}

}  // namespace
}  // namespace fsmc::tuning
