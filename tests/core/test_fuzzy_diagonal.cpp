#include "support/input_error.hpp"
#include "fsmc/core/fuzzy_diagonal.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/sliding_mode.hpp"
#include "support/allocation_counter.hpp"

namespace fsmc::fuzzy {
namespace {

using test::input_error_of;

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr double inf = std::numeric_limits<double>::infinity();

TEST(DiagonalRuleBase, HasThePapersSevenTermsAndAntiDiagonalRules) {
  const MamdaniRuleBase rb = diagonal_rule_base();
  EXPECT_EQ(rb.input().name, "S");
  EXPECT_EQ(rb.output().name, "U");
  EXPECT_THAT(rb.input().term_names, ElementsAre("SMB", "SMM", "SMS", "SZ", "SPS", "SPM", "SPB"));
  EXPECT_THAT(rb.output().term_names, ElementsAre("UMB", "UMM", "UMS", "UZ", "UPS", "UPM", "UPB"));
  EXPECT_EQ(rb.input().universe.min, -3.0);
  EXPECT_EQ(rb.output().universe.max, 3.0);
  ASSERT_EQ(rb.rules().size(), 7u);
  const std::vector<std::string> expected_consequent = {"UPB", "UPM", "UPS", "UZ",
                                                        "UMS", "UMM", "UMB"};
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(rb.rules()[i].input_term, i);
    EXPECT_EQ(rb.output().term_names[rb.rules()[i].output_term], expected_consequent[i]);
  }
}

TEST(DiagonalRuleBase, EvenlySpacedTermsPeakAtTheIntegersAndNeighboursCrossAtOneHalf) {
  EXPECT_THAT(diagonal_term_centres(1.0), ElementsAre(-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0));
  const MamdaniRuleBase rb = diagonal_rule_base();
  const auto& terms = rb.input().terms;
  for (int k = -3; k <= 3; ++k) {
    const auto i = static_cast<std::size_t>(k + 3);
    EXPECT_EQ(terms[i](k), 1.0) << rb.input().term_names[i];
    if (i + 1 < terms.size()) {
      EXPECT_EQ(terms[i](k + 0.5), 0.5);
      EXPECT_EQ(terms[i + 1](k + 0.5), 0.5);
      EXPECT_EQ(terms[i](k + 1.0), 0.0);  // each foot sits on the neighbour's centre
    }
  }
  // The end terms are shoulders: SMB is 1 all the way down, SPB all the way up.
  EXPECT_EQ(terms.front()(-inf), 1.0);
  EXPECT_EQ(terms.back()(inf), 1.0);
}

TEST(DiagonalRuleBase, TermsPartitionUnityForAnySpread) {
  for (const double alpha : {1.0, 0.5, 2.0, 3.0}) {
    const MamdaniRuleBase rb = diagonal_rule_base(alpha);
    for (int i = 0; i <= 600; ++i) {
      const double s = -3.0 + 0.01 * i;
      double sum = 0.0;
      int firing = 0;
      for (const Trapezoid& t : rb.input().terms) {
        sum += t(s);
        firing += t(s) > 0.0 ? 1 : 0;
      }
      ASSERT_NEAR(sum, 1.0, 1e-15) << "alpha " << alpha << ", S = " << s;
      ASSERT_LE(firing, 2);
    }
  }
}

TEST(DiagonalRuleBase, AtTheUniversesEndOnlyTheShoulderFiresAndGivesItsHalfTriangleCentroid) {
  // S = 3: only SPB fires, U = UMB, which on [-3, 3] is the half triangle on [-3, -2].
  const MamdaniRuleBase rb = diagonal_rule_base();
  EXPECT_NEAR(rb.evaluate(3.0), -3.0 + 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(rb.evaluate(-3.0), 3.0 - 1.0 / 3.0, 1e-15);
}

TEST(DiagonalRuleBase, MatchesHandComputedCentroidsBetweenCentres) {
  const MamdaniRuleBase rb = diagonal_rule_base();
  // S = 1/2: UZ and UMS both clipped at 1/2 join into the trapezoid (-2, -3/2, 1/2, 1) -> -1/2.
  EXPECT_NEAR(rb.evaluate(0.5), -0.5, 1e-15);
  EXPECT_NEAR(rb.evaluate(1.5), -1.5, 1e-15);  // symmetric union of UMS and UMM
  // S = 5/2: UMM and UMB at 1/2 make a 1/2-high plateau on [-3, -3/2] and a ramp down to -1:
  // area 7/8, moment -89/48 -> -89/42.
  EXPECT_NEAR(rb.evaluate(2.5), -89.0 / 42.0, 1e-15);
}

TEST(DiagonalRuleBase, IsZeroAtZero) {
  for (const double alpha : {1.0, 0.5, 2.0})
    EXPECT_NEAR(diagonal_rule_base(alpha).evaluate(0.0), 0.0, 1e-15);
}

// S from -3.5 to 3.5 in steps of 1e-3, crossing both ends of the universe.
std::vector<double> fine_sweep() {
  std::vector<double> s;
  for (int i = -3500; i <= 3500; ++i) s.push_back(1e-3 * i);
  return s;
}

TEST(DiagonalRuleBase, IsOddAndMonotoneNonIncreasingForAnySpread) {
  for (const double alpha : {1.0, 0.5, 0.8, 1.7, 3.0}) {
    const MamdaniRuleBase rb = diagonal_rule_base(alpha);
    double previous = inf;
    for (const double s : fine_sweep()) {
      const double u = rb.evaluate(s);
      ASSERT_NEAR(rb.evaluate(-s), -u, 1e-12) << "alpha " << alpha << ", S = " << s;
      ASSERT_LE(u, previous + 1e-12) << "alpha " << alpha << ", S = " << s;
      // Inside the universe it even falls strictly (condition d: larger |S|, larger K_fuzz).
      if (s > -3.0 + 1e-9 && s < 3.0 + 1e-9) {
        ASSERT_LT(u, previous) << "alpha " << alpha << ", S = " << s;
      }
      previous = u;
    }
  }
}

TEST(DiagonalRuleBase, IsBoundedAndConstantBeyondTheUniverse) {
  for (const double alpha : {1.0, 0.5, 2.0}) {
    const MamdaniRuleBase rb = diagonal_rule_base(alpha);
    // The largest |U| is the UMB half triangle's centroid, on [-3, c_-2].
    const double c2 = diagonal_term_centres(alpha)[5];
    const double u_max = 3.0 - (3.0 - c2) / 3.0;
    for (const double s : fine_sweep()) ASSERT_LE(std::abs(rb.evaluate(s)), u_max + 1e-15);
    ASSERT_LT(u_max, 3.0);
    EXPECT_NEAR(rb.evaluate(3.0), -u_max, 1e-15);
    for (const double s : {3.0 + 1e-12, 4.0, 1e3, inf}) EXPECT_EQ(rb.evaluate(s), rb.evaluate(3.0));
    for (const double s : {-3.0 - 1e-12, -4.0, -1e3, -inf})
      EXPECT_EQ(rb.evaluate(s), rb.evaluate(-3.0));
  }
}

TEST(DiagonalRuleBase, ExactCentroidEqualsTheMillionPointSampledOne) {
  for (const double alpha : {1.0, 2.0}) {
    const MamdaniRuleBase rb = diagonal_rule_base(alpha);
    for (int i = 0; i <= 30; ++i) {
      const double s = -3.0 + 0.2 * i + 0.0123;  // off the centres, so two rules fire
      EXPECT_NEAR(rb.evaluate(s), rb.evaluate_sampled(s, 1'000'000), 1e-6)
          << "alpha " << alpha << ", S = " << s;
    }
  }
}

TEST(DiagonalRuleBase, SampledCentroidErrorFallsWithTheSquareOfTheResolution) {
  // The paper's sets are continuous on the universe, so midpoint sampling errs only in the
  // cells that hold a kink, by O(h^2): tenfold resolution, about a hundredfold accuracy.
  const MamdaniRuleBase rb = diagonal_rule_base();
  std::vector<double> worst;
  for (const int n : {60, 600, 6000}) {
    double e = 0.0;
    for (int i = 0; i <= 60; ++i) {
      const double s = -3.0 + 0.1 * i + 0.0123;
      e = std::max(e, std::abs(rb.evaluate_sampled(s, n) - rb.evaluate(s)));
    }
    const double h = 6.0 / n;
    EXPECT_LT(e, 0.5 * h * h) << "N = " << n;
    worst.push_back(e);
  }
  for (std::size_t i = 0; i + 1 < worst.size(); ++i) {
    const double order = std::log10(worst[i] / worst[i + 1]);
    EXPECT_GT(order, 1.75);
    EXPECT_LT(order, 2.25);
  }
}

TEST(DiagonalRuleBase, EvaluateAllocatesNothing) {
  const MamdaniRuleBase rb = diagonal_rule_base();
  double sum = 0.0;
  const test::AllocationCounter counter;
  for (int i = -4000; i <= 4000; ++i) sum += rb.evaluate(1e-3 * i);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_NEAR(sum, 0.0, 1e-9);  // odd map over a symmetric sweep
}

TEST(DiagonalRuleBase, RejectsANonPositiveOrUnusableSpread) {
  for (const double alpha : {0.0, -1.0, std::nan(""), inf}) {
    EXPECT_THAT(input_error_of([&] { (void)diagonal_rule_base(alpha); }),
                AllOf(HasSubstr("spread_alpha"), HasSubstr("> 0")));
  }
  // So large that 3 (1/3)^alpha underflows: SZ and SPS would share a centre.
  EXPECT_THAT(input_error_of([] { (void)diagonal_rule_base(1e4); }),
              AllOf(HasSubstr("spread_alpha: 10000"), HasSubstr("coincide")));
  // The field a message names is the caller's (issue 20: the gains file's key, not a function).
  EXPECT_THAT(input_error_of([] { (void)diagonal_term_centres(1e4, "controllers.fuzzy.spread_alpha"); }),
              ::testing::StartsWith("controllers.fuzzy.spread_alpha: 10000 makes neighbouring term centres coincide"));
  fsmc::FuzzySmcGains gains;
  gains.spread_alpha = 1e4;
  EXPECT_THAT(input_error_of([&] { validate(gains, "controllers.fuzzy"); }),
              ::testing::StartsWith("controllers.fuzzy.spread_alpha: 10000 makes"));
}

// The closed form (DiagonalMap) against the generic exact centroid, an independent
// implementation (it sorts the breakpoints and integrates the upper envelope piece by piece).

//! The tuner's range of spread_alpha, [1/3, 3], log-spaced (both ends and 1 included), and
//! values beyond it on both sides.
std::vector<double> spreads() {
  std::vector<double> alphas;
  for (int i = 0; i <= 48; ++i) alphas.push_back(std::pow(3.0, -1.0 + i / 24.0));
  alphas.front() = 1.0 / 3.0;
  alphas.back() = 3.0;
  alphas[24] = 1.0;
  for (const double beyond : {0.1, 0.2, 5.0, 10.0}) alphas.push_back(beyond);
  return alphas;
}

//! S from -3.5 to 3.5 in steps of 1e-4, every centre, and the doubles either side of each.
std::vector<double> dense_sweep(const std::array<double, 7>& centres) {
  std::vector<double> s;
  for (int i = -35000; i <= 35000; ++i) s.push_back(1e-4 * i);
  for (const double c : centres)
    for (const double x : {std::nextafter(c, -inf), c, std::nextafter(c, inf)}) s.push_back(x);
  return s;
}

TEST(DiagonalMap, EqualsTheGenericExactCentroidOverADenseSweepForEverySpread) {
  for (const double alpha : spreads()) {
    const MamdaniRuleBase generic = diagonal_rule_base(alpha);
    const DiagonalMap closed(alpha);
    double worst = 0.0;
    for (const double s : dense_sweep(diagonal_term_centres(alpha)))
      worst = std::max(worst, std::abs(closed.evaluate(s) - generic.evaluate(s)));
    EXPECT_LE(worst, 1e-13) << "alpha " << alpha;
  }
}

TEST(DiagonalMap, MatchesHandComputedCentroids) {
  const DiagonalMap map;
  // The rule base's hand values (see MatchesHandComputedCentroidsBetweenCentres).
  EXPECT_NEAR(map.evaluate(0.5), -0.5, 1e-15);
  EXPECT_NEAR(map.evaluate(1.5), -1.5, 1e-15);
  EXPECT_NEAR(map.evaluate(2.5), -89.0 / 42.0, 1e-15);
  // On a centre one rule fires: at S = 1 UMS alone, a triangle on [-2, 0] -> -1; at S = 3 UMB's
  // half triangle on [-3, -2] -> -8/3.
  EXPECT_NEAR(map.evaluate(1.0), -1.0, 1e-15);
  EXPECT_NEAR(map.evaluate(3.0), -8.0 / 3.0, 1e-15);
  EXPECT_EQ(map.evaluate(0.0), 0.0);
}

TEST(DiagonalMap, IsExactlyOddAndConstantBeyondTheUniverse) {
  for (const double alpha : {1.0 / 3.0, 1.0, 3.0}) {
    const DiagonalMap map(alpha);
    for (const double s : fine_sweep()) ASSERT_EQ(map.evaluate(-s), -map.evaluate(s)) << "S = " << s;
    for (const double s : {3.0 + 1e-12, 4.0, 1e3, inf}) EXPECT_EQ(map.evaluate(s), map.evaluate(3.0));
    for (const double s : {-3.0 - 1e-12, -4.0, -1e3, -inf}) EXPECT_EQ(map.evaluate(s), map.evaluate(-3.0));
  }
}

TEST(DiagonalMap, ANaNInputGivesTheRuleBasesDefaultOutput) {
  EXPECT_EQ(DiagonalMap().evaluate(std::nan("")), diagonal_rule_base().evaluate(std::nan("")));
  EXPECT_EQ(DiagonalMap().evaluate(std::nan("")), 0.0);
}

TEST(DiagonalMap, KeepsItsSpreadAndRejectsWhatTheTermsReject) {
  EXPECT_EQ(DiagonalMap(1.7).spread_alpha(), 1.7);
  for (const double alpha : {0.0, -1.0, std::nan(""), inf, 1e4})
    EXPECT_THAT(input_error_of([&] { (void)DiagonalMap(alpha); }), HasSubstr("spread_alpha"));
}

TEST(DiagonalMap, EvaluateAllocatesNothing) {
  const DiagonalMap map(1.3);
  double sum = 0.0;
  const test::AllocationCounter counter;
  for (int i = -4000; i <= 4000; ++i) sum += map.evaluate(1e-3 * i);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_NEAR(sum, 0.0, 1e-9);  // odd map over a symmetric sweep
}

}  // namespace
}  // namespace fsmc::fuzzy
