#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "support/enum_table_checks.hpp"
#include "fsmc/core/errors.hpp"
#include "fsmc/tuning/search.hpp"
#include "support/input_error.hpp"

namespace fsmc::tuning {
namespace {

using ::testing::HasSubstr;

//! sum (x_i - c_i)^2: minimum 0 at c, known in closed form.
SearchFunction bowl(std::vector<double> c, int* calls = nullptr) {
  return [c, calls](std::span<const double> x) {
    if (calls) ++*calls;
    double f = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) f += (x[i] - c[i]) * (x[i] - c[i]);
    return SearchValue{.cost = f};
  };
}

TEST(Search, FindsTheMinimumOfABowlToTheTolerance) {
  for (Algorithm global : {Algorithm::crs2_lm, Algorithm::direct_l, Algorithm::isres, Algorithm::esch, Algorithm::none})
    for (Algorithm local : {Algorithm::bobyqa, Algorithm::sbplx, Algorithm::neldermead, Algorithm::cobyla}) {
      const std::vector<double> c{0.3, 0.72, 0.55};
      const SearchResult r = search(bowl(c), std::vector<double>{0.9, 0.1, 0.5},
                                    {.global_algorithm = global, .local_algorithm = local, .max_evaluations = 400});
      for (std::size_t i = 0; i < c.size(); ++i)
        EXPECT_NEAR(r.best_x[i], c[i], 2e-3) << to_string(global) << " + " << to_string(local);
      EXPECT_LT(r.best.cost, 1e-5);
      EXPECT_LE(r.evaluations, 400);
    }
}

TEST(Search, NeverReturnsWorseThanTheStartAndEvaluatesItFirst) {
  int calls = 0;
  // The start is the optimum: nothing can beat it.
  const SearchResult r = search(bowl({0.5, 0.5}, &calls), std::vector<double>{0.5, 0.5}, {.max_evaluations = 50});
  EXPECT_EQ(r.best_evaluation, 0);
  EXPECT_EQ(r.best.cost, 0.0);
  EXPECT_EQ(r.stages.front().name, "start");
  EXPECT_EQ(r.evaluations, calls);
}

TEST(Search, TheSameSeedGivesTheSameSearchAndAnotherSeedAnother) {
  std::vector<std::vector<double>> seen;
  auto rastrigin = [&](std::span<const double> x) {
    seen.emplace_back(x.begin(), x.end());
    double f = 0.0;
    for (double xi : x) {
      const double z = 8.0 * (xi - 0.4);
      f += z * z - 3.0 * std::cos(2.0 * 3.141592653589793 * z);
    }
    return SearchValue{.cost = f};
  };
  auto run = [&](std::uint64_t seed) {
    seen.clear();
    const SearchResult r =
        search(rastrigin, std::vector<double>{0.9, 0.9}, {.max_evaluations = 150, .seed = seed});
    return std::make_pair(r, seen);
  };
  const auto [a, points_a] = run(3);
  const auto [b, points_b] = run(3);
  const auto [c, points_c] = run(4);
  EXPECT_EQ(points_a, points_b);
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_EQ(a.best.cost, b.best.cost);
  EXPECT_NE(points_a, points_c);
}

//! Maximise x0 + x1 on the disc x0^2 + x1^2 <= 1/2: optimum (1/2, 1/2), cost -1, the constraint active.
SearchValue on_disc(std::span<const double> x) {
  return {.cost = -(x[0] + x[1]),
          .constraints = {(x[0] * x[0] + x[1] * x[1]) / 0.5 - 1.0},
          .feasible = x[0] * x[0] + x[1] * x[1] <= 0.5};
}

TEST(Search, AConstrainedSearchMeetsItsGoalAtTheConstrainedOptimum) {
  struct Pair {
    Algorithm global, local;
    bool wrapped;
  };
  for (const Pair& p : {Pair{Algorithm::isres, Algorithm::cobyla, false}, Pair{Algorithm::crs2_lm, Algorithm::bobyqa, true},
                        Pair{Algorithm::none, Algorithm::sbplx, true}}) {
    const SearchResult r = search(on_disc, std::vector<double>{0.05, 0.9},  // infeasible start
                                  {.global_algorithm = p.global, .local_algorithm = p.local, .max_evaluations = 1500});
    EXPECT_TRUE(r.best.feasible) << to_string(p.global) << " + " << to_string(p.local);
    EXPECT_NEAR(r.best.cost, -1.0, 2e-3) << to_string(p.global) << " + " << to_string(p.local);
    EXPECT_EQ(r.stages.back().augmented_lagrangian, p.wrapped);
  }
}

TEST(Search, AnInfeasibleStartIsBeatenByAnyFeasiblePoint) {
  const SearchValue feasible{.cost = 10.0, .constraints = {-0.1}, .feasible = true};
  const SearchValue infeasible{.cost = -10.0, .constraints = {0.2}, .feasible = false};
  const SearchValue less_infeasible{.cost = 0.0, .constraints = {0.1}, .feasible = false};
  EXPECT_TRUE(better(feasible, infeasible));
  EXPECT_FALSE(better(infeasible, feasible));
  EXPECT_TRUE(better(less_infeasible, infeasible));
  EXPECT_TRUE(better(SearchValue{.cost = 1.0}, SearchValue{.cost = 2.0}));
  EXPECT_FALSE(better(SearchValue{.cost = 2.0}, SearchValue{.cost = 2.0}));
}

TEST(Search, ADivergentRegionAndNonFiniteCostsDoNotBreakIt) {
  // Beyond x0 = 0.7 the "simulation" diverges: a flat large cost, and NaN or infinity in places.
  // The optimum (0.65, 0.3) sits right at its edge.
  int non_finite = 0;
  const SearchFunction f = [&](std::span<const double> x) {
    if (x[0] > 0.7) {
      if (x[1] > 0.8) {
        ++non_finite;
        return SearchValue{.cost = x[1] > 0.9 ? std::nan("") : INFINITY};
      }
      return SearchValue{.cost = 1e3 * (2.0 - x[1])};
    }
    return SearchValue{.cost = (x[0] - 0.65) * (x[0] - 0.65) + (x[1] - 0.3) * (x[1] - 0.3)};
  };
  const SearchResult r = search(f, std::vector<double>{0.1, 0.9}, {.max_evaluations = 400});
  EXPECT_GT(non_finite, 0) << "the test never reached the non-finite corner";
  EXPECT_TRUE(std::isfinite(r.best.cost));
  EXPECT_NEAR(r.best_x[0], 0.65, 5e-3);
  EXPECT_NEAR(r.best_x[1], 0.3, 5e-3);
}

TEST(Search, TheEvaluationBudgetIsKeptExactly) {
  int calls = 0;
  // Rugged enough that no stage converges before the budget.
  const SearchFunction f = [&](std::span<const double> x) {
    ++calls;
    return SearchValue{.cost = std::sin(50.0 * x[0]) * std::cos(37.0 * x[1]) + x[0]};
  };
  const SearchResult r = search(f, std::vector<double>{0.5, 0.5}, {.max_evaluations = 77, .x_tolerance = 0.0,
                                                                     .f_tolerance = 0.0});
  EXPECT_EQ(r.evaluations, 77);
  EXPECT_EQ(calls, 77);
  EXPECT_EQ(r.termination, TerminationType::budget_reached);
  EXPECT_EQ(r.budget, Budget::evaluations);
  int sum = 0;
  for (const SearchStage& s : r.stages) sum += s.evaluations;
  EXPECT_EQ(sum, 77);
  EXPECT_EQ(r.stages[1].nlopt_result_name, "MAXEVAL_REACHED");
}

TEST(Search, TheStopFlagEndsTheSearchWithTheBestSoFar) {
  std::atomic<bool> stop{false};
  int calls = 0;
  const auto base = bowl({0.2, 0.2});
  const SearchFunction f = [&](std::span<const double> x) {
    if (++calls == 30) stop = true;  // as a signal handler would, mid-search
    return base(x);
  };
  const SearchResult r = search(f, std::vector<double>{0.9, 0.9}, {.max_evaluations = 1000, .stop = &stop});
  EXPECT_EQ(r.termination, TerminationType::user_stop);
  EXPECT_EQ(r.evaluations, 30);
  EXPECT_LT(r.best.cost, 2.0 * 0.49);  // better than the start
  EXPECT_THAT(r.message, HasSubstr("stopped on request after 30 evaluations"));
}

TEST(Search, TheTimeBudgetEndsTheSearch) {
  const auto base = bowl({0.2, 0.2});
  const SearchFunction slow = [&](std::span<const double> x) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    return base(x);
  };
  const SearchResult r = search(slow, std::vector<double>{0.9, 0.9},
                                {.max_evaluations = 100000, .max_time_s = 0.1, .x_tolerance = 0.0, .f_tolerance = 0.0});
  EXPECT_EQ(r.termination, TerminationType::budget_reached);
  EXPECT_EQ(r.budget, Budget::time);
  EXPECT_LT(r.evaluations, 100000);
}

TEST(Search, MultiStartPolishesFromDistinctPoints) {
  const SearchResult r = search(bowl({0.8, 0.1}), std::vector<double>{0.1, 0.9}, {.max_evaluations = 600, .starts = 3});
  ASSERT_EQ(r.stages.size(), 5u);
  EXPECT_EQ(r.stages[2].name, "local 1");
  EXPECT_EQ(r.stages[4].name, "local 3");
  EXPECT_LT(r.best.cost, 1e-6);
}

TEST(Search, ReportsProgressInOrderAndOnceAtTheEnd) {
  struct Recorder final : ProgressCallback {
    std::vector<SearchProgress> reports;
    void operator()(const SearchProgress& p) override { reports.push_back(p); }
  } recorder;
  const std::vector<SearchProgress>& reports = recorder.reports;
  const SearchResult r = search(bowl({0.3, 0.3}), std::vector<double>{0.9, 0.9},
                                {.max_evaluations = 60, .progress = &recorder, .progress_interval_s = 0.0});
  ASSERT_GE(reports.size(), 2u);
  for (std::size_t i = 1; i < reports.size(); ++i) {
    EXPECT_GE(reports[i].evaluations, reports[i - 1].evaluations);
    EXPECT_LE(reports[i].best_cost, reports[i - 1].best_cost);
  }
  EXPECT_TRUE(reports.back().finished);
  EXPECT_EQ(reports.back().evaluations, r.evaluations);
  EXPECT_EQ(reports.back().best_cost, r.best.cost);
  EXPECT_EQ(reports.back().max_evaluations, 60);
  EXPECT_EQ(std::count_if(reports.begin(), reports.end(), [](const auto& p) { return p.finished; }), 1);
}

TEST(Search, RejectsOptionsOutOfRange) {
  const auto f = bowl({0.5});
  auto error = [&](SearchOptions o) {
    return test::input_error_of([&] { (void)search(f, std::vector<double>{0.5}, o); });
  };
  EXPECT_THAT(error({.max_evaluations = 0}), HasSubstr("max_evaluations must be >= 1, got 0"));
  EXPECT_THAT(error({.global_algorithm = Algorithm::bobyqa}), HasSubstr("global_algorithm must be a global algorithm"));
  EXPECT_THAT(error({.local_algorithm = Algorithm::crs2_lm}), HasSubstr("local_algorithm must be a local algorithm"));
  EXPECT_THAT(error({.global_share = 1.5}), HasSubstr("global_share must be in [0, 1], got 1.5"));
  EXPECT_THAT(error({.max_time_s = 0.0}), HasSubstr("max_time_s must be > 0"));
  EXPECT_THAT(error({.starts = 0}), HasSubstr("starts must be >= 1, got 0"));
  EXPECT_THAT(error({.population = -3}), HasSubstr("population"));
  EXPECT_THAT(error({.initial_step = 0.0}), HasSubstr("initial_step must be in (0, 1], got 0"));
  EXPECT_THAT(test::input_error_of([&] { (void)search(f, std::vector<double>{}, {}); }),
              HasSubstr("at least one free parameter"));
}

TEST(Algorithm, NamesRoundTripInOursAndNloptsSpelling) {
  test::check_enum_table<Algorithm>();
  EXPECT_EQ(parse_enum<Algorithm>("GN_CRS2_LM", "--global"), Algorithm::crs2_lm);
  EXPECT_EQ(parse_enum<Algorithm>("LN_BOBYQA", "--local"), Algorithm::bobyqa);
  EXPECT_EQ(to_string(Algorithm::bobyqa), "bobyqa");  // the alias is never the name
  EXPECT_THAT(test::input_error_of([] { (void)parse_enum<Algorithm>("lbfgs", "--global"); }),
              HasSubstr("--global: expected none, crs2_lm, direct_l, isres, esch, bobyqa, sbplx, neldermead or cobyla"));
  EXPECT_TRUE(is_global(Algorithm::direct_l));
  EXPECT_FALSE(is_global(Algorithm::sbplx));
  EXPECT_TRUE(takes_constraints(Algorithm::cobyla));
  EXPECT_FALSE(takes_constraints(Algorithm::bobyqa));
  EXPECT_EQ(to_string(TerminationType::user_stop), "user_stop");
}

}  // namespace
}  // namespace fsmc::tuning
