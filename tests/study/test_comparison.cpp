#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "fsmc/study/comparison.hpp"

namespace fsmc::study {
namespace {

TEST(Percentile, InterpolatesBetweenTheSortedValuesAndIgnoresTheNonFinite) {
  EXPECT_DOUBLE_EQ(percentile({3.0, 1.0, 2.0, NAN, INFINITY}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(percentile({1.0, 2.0, 3.0, 4.0, 5.0}, 0.95), 4.8);  // 1 + 0.95 x 4 places in
  EXPECT_TRUE(std::isnan(percentile({}, 0.5)));
}

TEST(HeldOutFront, IsInterpolatedInLogLogAndWidenedByTenPercent) {
  ControllerStudy c{.kind = ControllerKind::fuzzy, .name = "fuzzy"};
  c.held_out_front = {{.iae = 1e-4, .chattering = 100.0}, {.iae = 1e-6, .chattering = 1.0}, {.diverged = true}};
  const HeldOutFront f = held_out_front(c);
  ASSERT_EQ(f.chattering.size(), 2u);  // the diverged point is left out, the rest sorted
  EXPECT_EQ(f.chattering.front(), 1.0);
  EXPECT_NEAR(*iae_at(f, 10.0), 1e-5, 1e-18);  // half way in log-log
  EXPECT_EQ(*iae_at(f, 105.0), 1e-4);          // inside the widened range: the end value
  EXPECT_FALSE(iae_at(f, 120.0).has_value());
  EXPECT_FALSE(iae_at(f, 0.8).has_value());
}

TEST(MatchedComparison, CountsPointsDominatedOnBothMeasures) {
  StudyResult r;
  ControllerStudy fuzzy{.kind = ControllerKind::fuzzy, .name = "fuzzy"};
  ControllerStudy boundary{.kind = ControllerKind::boundary, .name = "boundary"};
  fuzzy.held_out_front = {{.iae = 1e-6, .chattering = 0.3}, {.iae = 5e-6, .chattering = 0.28}};
  boundary.held_out_front = {{.iae = 2e-6, .chattering = 0.31}, {.iae = 1e-7, .chattering = 1e4}};
  r.controllers = {fuzzy, boundary};
  const MatchedComparison m = matched_comparison(r);
  EXPECT_EQ(m.boundary_points_dominated_by_fuzzy, 1u);  // (0.31, 2e-6) by (0.3, 1e-6)
  EXPECT_EQ(m.fuzzy_points_dominated_by_boundary, 0u);
  EXPECT_EQ(m.boundary_points, 2u);
  ASSERT_FALSE(m.levels.empty());
  EXPECT_GE(m.shared_levels, 1u);  // 0.3 and 0.31 are within each other's widened range
}

}  // namespace
}  // namespace fsmc::study
