#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "fsmc/core/errors.hpp"
#include "fsmc/tuning/pareto.hpp"
#include "support/input_error.hpp"
#include "tuning_fixture.hpp"

namespace fsmc::tuning {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(NonDominated, KeepsExactlyThePointsNoOtherBeats) {
  const std::vector<std::array<double, 2>> points{{3, 1}, {1, 3}, {2, 2}, {2, 2.5}, {4, 4}, {1, 3}, {0.5, 5}, {3, 0.5}};
  // (2, 2.5) loses to (2, 2); (4, 4) to all; the second (1, 3) equals the first; (3, 1) to (3, 0.5).
  EXPECT_THAT(non_dominated(points), ElementsAre(6, 1, 2, 7));
  EXPECT_TRUE(non_dominated({}).empty());
}

TEST(ChatterWeightGrid, IsLogarithmicWithExactEnds) {
  const auto grid = chatter_weight_grid({.points = 5, .min_chatter_weight = 1e-2, .max_chatter_weight = 1e2});
  ASSERT_EQ(grid.size(), 5u);
  EXPECT_EQ(grid.front(), 1e-2);
  EXPECT_EQ(grid.back(), 1e2);
  for (std::size_t i = 1; i < grid.size(); ++i) EXPECT_NEAR(grid[i] / grid[i - 1], 10.0, 1e-12);
  EXPECT_THAT(test::input_error_of([] { (void)chatter_weight_grid({.points = 1}); }), HasSubstr("points must be >= 2, got 1"));
  EXPECT_THAT(test::input_error_of([] { (void)chatter_weight_grid({.min_chatter_weight = 0.0}); }),
              HasSubstr("min_chatter_weight must be finite and > 0"));
  EXPECT_THAT(test::input_error_of([] { (void)chatter_weight_grid({.min_chatter_weight = 2.0, .max_chatter_weight = 1.0}); }),
              HasSubstr("max_chatter_weight must be > min_chatter_weight (2), got 1"));
}

TEST(ParetoFront, TradesTrackingForChatteringAlongTheSweep) {
  const auto cases = test::short_case();
  TuningOptions options;
  options.search.max_evaluations = 40;
  const ParetoOptions pareto{.points = 3, .min_chatter_weight = 0.01, .max_chatter_weight = 10.0};
  const ParetoResult r = pareto_front(ControllerKind::boundary, cases, options, pareto);
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_EQ(r.start_error_ratio, 1.0);
  EXPECT_EQ(r.start_chatter_ratio, 1.0);
  int evaluations = 0;
  for (const ParetoPoint& p : r.points) evaluations += p.evaluations;
  EXPECT_EQ(evaluations, r.evaluations);
  EXPECT_EQ(r.parameter_names.size(), 5u);
  // Warm starts: point i starts from point i + 1's best, so under its own weights it is at least
  // as good as that one (J = E/E_ref + w C/C_ref, no penalties here).
  for (std::size_t i = 0; i + 1 < r.points.size(); ++i) {
    const ParetoPoint& p = r.points[i];
    const ParetoPoint& q = r.points[i + 1];
    EXPECT_LT(p.chatter_weight, q.chatter_weight);
    EXPECT_LE(p.error_ratio + p.chatter_weight * p.chatter_ratio, q.error_ratio + p.chatter_weight * q.chatter_ratio);
  }
  // A heavy chatter weight buys less chattering, a light one less error.
  EXPECT_LT(r.points.back().chatter_ratio, r.points.front().chatter_ratio);
  EXPECT_GT(r.points.back().error_ratio, r.points.front().error_ratio);

  // The all-evaluations front: sorted, mutually non-dominated, and nothing evaluated beats it.
  ASSERT_FALSE(r.front.empty());
  for (std::size_t i = 1; i < r.front.size(); ++i) {
    EXPECT_GT(r.front[i].error_ratio, r.front[i - 1].error_ratio);
    EXPECT_LT(r.front[i].chatter_ratio, r.front[i - 1].chatter_ratio);
  }
  for (const auto& p : r.all_points) {
    const bool covered = std::any_of(r.front.begin(), r.front.end(), [&](const FrontPoint& f) {
      return f.error_ratio <= p[0] && f.chatter_ratio <= p[1];
    });
    EXPECT_TRUE(covered) << p[0] << ", " << p[1];
  }
  for (const ParetoPoint& p : r.points) {
    const bool on_or_behind = std::any_of(r.front.begin(), r.front.end(), [&](const FrontPoint& f) {
      return f.error_ratio <= p.error_ratio && f.chatter_ratio <= p.chatter_ratio;
    });
    EXPECT_TRUE(on_or_behind);
  }
  // Each front point carries the absolutes its ratios were made of (one case: E / E_ref exactly).
  for (const FrontPoint& f : r.front) {
    EXPECT_EQ(f.error / r.error_reference, f.error_ratio);
    EXPECT_EQ(f.chattering / r.chatter_reference, f.chatter_ratio);
  }
}

TEST(ParetoFront, StopsAfterThePointTheStopFlagInterrupts) {
  const auto cases = test::short_case();
  std::atomic<bool> stop{true};  // raised before the sweep: the first point ends at its start
  TuningOptions options;
  options.search.max_evaluations = 40;
  options.search.stop = &stop;
  const ParetoResult r = pareto_front(ControllerKind::pid, cases, options, {.points = 4});
  EXPECT_TRUE(r.stopped);
  ASSERT_EQ(r.points.size(), 1u);
  EXPECT_EQ(r.points[0].chatter_weight, 10.0);
  EXPECT_EQ(r.points[0].evaluations, 1);
}

TEST(ParetoResult, BriefReportSaysTheSweepAndEveryPointOnItsOwnLine) {
  ParetoResult r;
  r.kind = ControllerKind::boundary;
  r.points = {ParetoPoint{.chatter_weight = 10.0, .error_ratio = 2.0, .chatter_ratio = 0.25},
              ParetoPoint{.chatter_weight = 0.1, .error_ratio = 0.5, .chatter_ratio = 0.75, .dominated = true}};
  r.front.resize(3);
  r.evaluations = 80;
  r.time_s = 1.25;
  r.stopped = true;
  EXPECT_EQ(r.brief_report(),
            "Pareto front of the boundary controller: 2 points, 3 non-dominated evaluations, 80 evaluations in 1.2 s"
            " (stopped early)\n"
            "   point    w_chatter      E/E_ref C/C_ref\n"
            "       1           10            2         0.25\n"
            "       2          0.1          0.5         0.75  (dominated)\n");
}

TEST(ParetoFront, NeedsAnErrorWeight) {
  const auto cases = test::short_case();
  TuningOptions options;
  options.objective.error_weight = 0.0;
  EXPECT_THAT(test::input_error_of([&] { (void)pareto_front(ControllerKind::pid, cases, options); }),
              HasSubstr("objective.error_weight must be > 0 for a Pareto sweep, got 0"));
}

}  // namespace
}  // namespace fsmc::tuning
