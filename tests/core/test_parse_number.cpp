// Text to number (core/parse_number.hpp), the one way of every reader but YAML: the whole text
// is the number, C syntax with a leading '+' allowed, and nothing else.
#include "fsmc/core/parse_number.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/input_error.hpp"

namespace fsmc {
namespace {

TEST(ParseNumber, TheWholeTextIsTheNumber) {
  EXPECT_EQ(to_number("0.5"), 0.5);
  EXPECT_EQ(to_number("+0.5"), 0.5);
  EXPECT_EQ(to_number("-2e-3"), -2e-3);
  EXPECT_EQ(to_number("1E6"), 1e6);
  EXPECT_EQ(to_number(".25"), 0.25);
  EXPECT_EQ(to_number("inf"), std::numeric_limits<double>::infinity());
  EXPECT_EQ(to_number("-Infinity"), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(to_number("+inf"), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(*to_number("NaN")));
  for (const char* bad : {"", " 1", "1 ", "1x", "++1", "+-1", "+", "-", "0x10", "1,5", "e5", "1e", "--1"})
    EXPECT_FALSE(to_number(bad)) << "'" << bad << "'";
}

TEST(ParseNumber, WholeNumbersAreDecimalDigitsOnly) {
  EXPECT_EQ(to_whole_number("0"), 0u);
  EXPECT_EQ(to_whole_number("18446744073709551615"), 18446744073709551615u);
  for (const char* bad : {"", "+1", "-1", "1.0", " 1", "18446744073709551616", "1e3"})
    EXPECT_FALSE(to_whole_number(bad)) << "'" << bad << "'";
}

TEST(ParseNumber, ANumberThatIsNotOneOrNotFiniteNamesTheField) {
  EXPECT_EQ(parse_number("+3.5", "--gain"), 3.5);
  EXPECT_EQ(test::input_error_of([] { (void)parse_number("3.5x", "--gain"); }),
            "--gain: expected a finite number, got '3.5x'");
  EXPECT_EQ(test::input_error_of([] { (void)parse_number("inf", "--gain"); }),
            "--gain: expected a finite number, got 'inf'");
  try {
    (void)parse_number("nan", "weights.error");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.place().key, "weights.error");
  }
}

}  // namespace
}  // namespace fsmc
