// uniform_01 and uniform_01_never_zero against values derived by hand from the C++ standard's own
// check of std::mt19937_64 ([rand.predef]: the 10000th output of a default-constructed engine is
// 9981545732273789042), and their ranges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>

#include "fsmc/core/uniform_draws.hpp"

namespace fsmc {
namespace {

TEST(UniformDraws, TheStandardsCheckValue) {
  // 9981545732273789042 >> 11 = 4873801627086811; / 2^53 = 0.5411006783847329.
  std::mt19937_64 generator;
  generator.discard(9999);
  EXPECT_EQ(uniform_01(generator), 4873801627086811.0 / 9007199254740992.0);
  std::mt19937_64 again;
  again.discard(9999);
  EXPECT_EQ(uniform_01_never_zero(again), 4873801627086812.0 / 9007199254740992.0);
}


TEST(UniformDraws, StayInTheirRanges) {
  // [0, 1) and (0, 1], and spread over them.
  std::mt19937_64 generator;
  double lowest = 1.0, highest = 0.0, lowest_never_zero = 1.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = uniform_01(generator);
    const double v = uniform_01_never_zero(generator);
    lowest = std::min(lowest, u);
    highest = std::max(highest, u);
    lowest_never_zero = std::min(lowest_never_zero, v);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ASSERT_GT(v, 0.0);
    ASSERT_LE(v, 1.0);
  }
  // 100 000 draws spread over the interval (a uniform's extremes are within ~1e-4 of its ends).
  EXPECT_LT(lowest, 1e-3);
  EXPECT_GT(highest, 1.0 - 1e-3);
  EXPECT_LT(lowest_never_zero, 1e-3);
}

}  // namespace
}  // namespace fsmc
