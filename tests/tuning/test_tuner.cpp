#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "fsmc/core/errors.hpp"
#include "fsmc/tuning/tuner.hpp"
#include "support/input_error.hpp"
#include "tuning_fixture.hpp"

namespace fsmc::tuning {
namespace {

using ::testing::HasSubstr;

TEST(TuneGains, LandsWithinOnePercentOfTheOptimumOfAnExhaustiveGrid) {
  // The boundary-layer law with only k and phi free: a 2-D problem whose optimum an exhaustive
  // grid finds (a 21 x 21 grid over the unit box, then 11 x 11 within one cell of its best).
  const auto cases = test::short_case();
  const std::vector<ParameterSetting> fixed{{.name = "c0", .fixed = 1e4}, {.name = "c1", .fixed = 200.0},
                                            {.name = "epsilon", .fixed = 0.1}};
  const ParameterSpace space(ControllerKind::boundary, cases[0].scenario.gains, fixed);
  Objective objective(ControllerKind::boundary, cases, space.start_gains(), {.threads = 1});
  double grid = INFINITY;
  std::array<double, 2> at{};
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) {
      const std::array<double, 2> x{i / 20.0, j / 20.0};
      const double c = objective.evaluate(space.gains_at(x)).cost;
      if (c < grid) grid = c, at = x;
    }
  const std::array<double, 2> centre = at;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j) {
      const std::array<double, 2> x{std::clamp(centre[0] + i / 100.0, 0.0, 1.0), std::clamp(centre[1] + j / 100.0, 0.0, 1.0)};
      grid = std::min(grid, objective.evaluate(space.gains_at(x)).cost);
    }
  ASSERT_LT(grid, 0.8 * 1.1) << "the grid's optimum must be well below the start for the test to bite";

  for (std::uint64_t seed : {1u, 2u}) {
    TuningOptions options{.search = {.max_evaluations = 200, .seed = seed}, .parameters = fixed};
    options.objective.threads = 1;
    const TuningResult r = tune_gains(ControllerKind::boundary, cases, options);
    EXPECT_LE(r.best.cost, 1.01 * grid) << "seed " << seed;
    EXPECT_GE(r.best.cost, 0.99 * grid) << "the grid is too coarse to be the reference";
    EXPECT_EQ(r.best_gains.boundary.epsilon, 0.1);
  }
}

class EveryController : public ::testing::TestWithParam<ControllerKind> {};

TEST_P(EveryController, TheTunedCostIsNeverAboveTheStartingGains) {
  const auto cases = test::short_case();
  const TuningResult r = tune_gains(GetParam(), cases, {.search = {.max_evaluations = 40}});
  EXPECT_DOUBLE_EQ(r.start.cost, 1.1);
  EXPECT_LE(r.best.cost, r.start.cost);
  EXPECT_TRUE(r.improved()) << "40 evaluations from hand-picked gains always find better ones here";
  // The history is the search as it went: one entry per evaluation, the best never worsening,
  // and the best entry is the reported best.
  ASSERT_EQ(static_cast<int>(r.history.size()), r.search_result.evaluations);
  EXPECT_EQ(r.history.front().stage, "start");
  for (std::size_t i = 1; i < r.history.size(); ++i) EXPECT_LE(r.history[i].best_cost, r.history[i - 1].best_cost);
  EXPECT_EQ(r.history.back().best_cost, r.best.cost);
  int in_stages = 0;
  for (const SearchStage& s : r.search_result.stages) in_stages += s.evaluations;
  EXPECT_EQ(in_stages, r.search_result.evaluations);
  // The gains reported are the ones that cost that much.
  Objective check(GetParam(), cases, cases[0].scenario.gains);
  EXPECT_EQ(check.evaluate(r.best_gains).cost, r.best.cost);
  EXPECT_EQ(r.best_values, ParameterSpace(GetParam(), cases[0].scenario.gains).values_of(r.best_gains));
}

INSTANTIATE_TEST_SUITE_P(AllControllers, EveryController, ::testing::ValuesIn(all_controller_kinds),
                         [](const auto& p) { return std::string(to_string(p.param)); });

TEST(TuneGains, TheSameSeedGivesTheSameResult) {
  const auto cases = test::short_case();
  const TuningOptions options{.search = {.max_evaluations = 60, .seed = 9}};
  const TuningResult a = tune_gains(ControllerKind::boundary, cases, options);
  const TuningResult b = tune_gains(ControllerKind::boundary, cases, options);
  EXPECT_EQ(a.best_values, b.best_values);
  EXPECT_EQ(a.best.cost, b.best.cost);
  EXPECT_EQ(a.search_result.evaluations, b.search_result.evaluations);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) EXPECT_EQ(a.history[i].values, b.history[i].values);
  TuningOptions other = options;
  other.search.seed = 10;
  const TuningResult c = tune_gains(ControllerKind::boundary, cases, other);
  EXPECT_NE(c.history[5].values, a.history[5].values) << "the seed does not reach the search";
}

TEST(TuneGains, AConstrainedRunMeetsItsHardGoal) {
  // Minimise chattering subject to max |e| <= half what the starting gains reach: the start
  // misses the goal, the result must meet it.
  const auto cases = test::short_case();
  Objective probe(ControllerKind::boundary, cases, cases[0].scenario.gains);
  const double e_max = 0.5 * probe.evaluate(cases[0].scenario.gains).max_abs_error;
  TuningOptions options;
  options.objective = {.error_weight = 0.0, .chatter_weight = 1.0, .max_error = e_max};
  options.search = {.global_algorithm = Algorithm::isres, .local_algorithm = Algorithm::cobyla, .max_evaluations = 250};
  const TuningResult r = tune_gains(ControllerKind::boundary, cases, options);
  EXPECT_FALSE(r.start.feasible);
  EXPECT_TRUE(r.best.feasible);
  EXPECT_LE(r.best.max_abs_error, e_max * (1.0 + 1e-6));
  ASSERT_EQ(r.best.constraints.size(), 1u);
  EXPECT_LE(r.best.constraints[0], 1e-6);
}

TEST(TuneGains, ADivergentRegionOfTheBoxDoesNotBreakTheSearch) {
  // Without an actuator limit, k beyond ~0.67 makes the sampled loop unstable: most of this box
  // diverges.
  auto cases = test::short_case();
  cases[0].scenario.simulation.u_max_v = std::numeric_limits<double>::infinity();
  TuningOptions options{.search = {.max_evaluations = 120}, .parameters = {{.name = "k", .lower = 0.0, .upper = 3.0}}};
  const TuningResult r = tune_gains(ControllerKind::classic, cases, options);
  const auto diverged = std::count_if(r.history.begin(), r.history.end(), [](const auto& h) { return h.evaluation.diverged; });
  EXPECT_GT(diverged, 10) << "the box was meant to be mostly divergent";
  EXPECT_FALSE(r.best.diverged);
  EXPECT_LT(r.best.cost, r.start.cost);
  for (const HistoryEntry& h : r.history) EXPECT_TRUE(std::isfinite(h.evaluation.cost));
  EXPECT_NE(r.search_result.termination, TerminationType::failure);
}

TEST(TuneGains, TheRobustSetIsTunedAsAWhole) {
  const auto cases = robust_cases(test::short_scenario());
  const TuningResult r = tune_gains(ControllerKind::boundary, cases, {.search = {.max_evaluations = 30}});
  EXPECT_EQ(r.case_names.size(), 5u);
  EXPECT_EQ(r.best.cases.size(), 5u);
  EXPECT_LE(r.best.cost, r.start.cost);
  EXPECT_GT(r.start.cost, 1.1) << "the other cases are harder than the nominal one";
}

TEST(TuneGains, ReportsGivenVersusUsedAndABriefReport) {
  const auto cases = test::short_case();
  TuningOptions options{.search = {.max_evaluations = 25},
                        .parameters = {{.name = "c0", .lower = 2e4, .upper = 1e5}, {.name = "epsilon", .fixed = 0.05}}};
  const TuningResult r = tune_gains(ControllerKind::classic, cases, options);
  EXPECT_EQ(r.parameters[0].given, 1e4);
  EXPECT_EQ(r.parameters[0].start, 2e4);
  EXPECT_EQ(r.start_gains.classic.surface.c0, 2e4);
  EXPECT_TRUE(r.parameters[3].fixed);
  EXPECT_EQ(r.best_gains.classic.epsilon, 0.05);
  EXPECT_GE(r.best_gains.classic.surface.c0, 2e4);
  EXPECT_LE(r.best_gains.classic.surface.c0, 1e5);
  EXPECT_EQ(r.search_result.termination, TerminationType::budget_reached);
  const std::string report = r.brief_report();
  EXPECT_THAT(report, HasSubstr("classic controller on 1 case (nominal)"));
  EXPECT_THAT(report, HasSubstr("25 evaluations"));
  EXPECT_THAT(report, HasSubstr("epsilon"));
  EXPECT_THAT(report, HasSubstr("(fixed)"));
  EXPECT_THAT(report, HasSubstr("budget_reached (evaluations)"));
}

TEST(TuneGains, RejectsBadInputBeforeSearching) {
  const auto cases = test::short_case();
  auto error = [&](TuningOptions o) {
    return test::input_error_of([&] { (void)tune_gains(ControllerKind::fuzzy, cases, o); });
  };
  EXPECT_THAT(error({.parameters = {{.name = "phi"}}}), HasSubstr("'phi' is not a parameter of the fuzzy controller"));
  EXPECT_THAT(error({.parameters = {{.name = "c1", .lower = 300.0, .upper = 100.0}}}),
              HasSubstr("the lower bound 300 is above the upper bound 100"));
  EXPECT_THAT(error({.search = {.max_evaluations = 0}}), HasSubstr("max_evaluations must be >= 1"));
  EXPECT_THAT(error({.objective = {.chatter_weight = -0.1}}), HasSubstr("chatter_weight must be finite and >= 0"));
  EXPECT_THAT(test::input_error_of([&] { (void)tune_gains(ControllerKind::fuzzy, {}, {}); }), HasSubstr("empty"));
  Objective objective(ControllerKind::pid, cases, cases[0].scenario.gains);
  const ParameterSpace fuzzy(ControllerKind::fuzzy, cases[0].scenario.gains);
  EXPECT_THAT(test::input_error_of([&] { (void)tune_gains(objective, fuzzy, {}); }),
              HasSubstr("the parameters are those of the fuzzy controller"));
}

}  // namespace
}  // namespace fsmc::tuning
