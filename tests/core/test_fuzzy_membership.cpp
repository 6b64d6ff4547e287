#include "support/input_error.hpp"
#include "fsmc/core/fuzzy_membership.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"

namespace fsmc::fuzzy {
namespace {

using test::input_error_of;

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

LinguisticVariable three_terms() {
  return {.name = "S",
          .universe = {.min = -3.0, .max = 3.0},
          .term_names = {"N", "Z", "P"},
          .terms = {left_shoulder(-3.0, 0.0), triangle(-3.0, 0.0, 3.0), right_shoulder(0.0, 3.0)}};
}

TEST(Trapezoid, IsZeroAtTheFeetOneOnThePlateauAndLinearOnTheEdges) {
  const Trapezoid t{.a = -1.0, .b = 1.0, .c = 2.0, .d = 6.0};
  EXPECT_EQ(t(-1.0), 0.0);
  EXPECT_EQ(t(6.0), 0.0);
  EXPECT_EQ(t(-5.0), 0.0);
  EXPECT_EQ(t(7.0), 0.0);
  EXPECT_EQ(t(1.0), 1.0);
  EXPECT_EQ(t(1.5), 1.0);
  EXPECT_EQ(t(2.0), 1.0);
  EXPECT_EQ(t(0.0), 0.5);   // (0 - a) / (b - a)
  EXPECT_EQ(t(5.0), 0.25);  // (d - 5) / (d - c)
  EXPECT_EQ(t(3.0), 0.75);
}

TEST(Trapezoid, TriangleHasItsPeakAtOneAndCrossesOneHalfMidwayUpEachEdge) {
  const Trapezoid t = triangle(-2.0, 0.0, 4.0);
  EXPECT_EQ(t.b, t.c);
  EXPECT_EQ(t(0.0), 1.0);
  EXPECT_EQ(t(-2.0), 0.0);
  EXPECT_EQ(t(4.0), 0.0);
  EXPECT_EQ(t(-1.0), 0.5);
  EXPECT_EQ(t(2.0), 0.5);
  EXPECT_EQ(t(-0.5), 0.75);
}

TEST(Trapezoid, StaysInTheUnitIntervalAndIsMonotoneOnEachSideOfThePlateau) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  const Trapezoid t{.a = -2.0, .b = -0.5, .c = 0.25, .d = 3.0};
  for (int i = 0; i < 2000; ++i) {
    const double x = u(rng);
    const double y = x + 1e-3;
    ASSERT_GE(t(x), 0.0);
    ASSERT_LE(t(x), 1.0);
    if (y <= t.b) {
      ASSERT_LE(t(x), t(y)) << x;
    }
    if (x >= t.c) {
      ASSERT_GE(t(x), t(y)) << x;
    }
  }
}

TEST(Trapezoid, LeftShoulderIsOneAllTheWayDownToMinusInfinity) {
  const Trapezoid t = left_shoulder(-2.0, 0.0);
  EXPECT_EQ(t.a, -inf);
  EXPECT_EQ(t.b, -inf);
  EXPECT_EQ(t(-inf), 1.0);
  EXPECT_EQ(t(-1e300), 1.0);
  EXPECT_EQ(t(-2.0), 1.0);
  EXPECT_EQ(t(-1.0), 0.5);
  EXPECT_EQ(t(0.0), 0.0);
  EXPECT_EQ(t(inf), 0.0);
}

TEST(Trapezoid, RightShoulderIsOneAllTheWayUpToPlusInfinity) {
  const Trapezoid t = right_shoulder(1.0, 3.0);
  EXPECT_EQ(t.c, inf);
  EXPECT_EQ(t.d, inf);
  EXPECT_EQ(t(inf), 1.0);
  EXPECT_EQ(t(1e300), 1.0);
  EXPECT_EQ(t(3.0), 1.0);
  EXPECT_EQ(t(2.5), 0.75);
  EXPECT_EQ(t(1.0), 0.0);
  EXPECT_EQ(t(-inf), 0.0);
}

TEST(Trapezoid, VerticalEdgeJumpsAndItsEdgePointBelongsToThePlateau) {
  // A shoulder cut at the universe's end: {-3, -3, -3, -2}.
  const Trapezoid cut{.a = -3.0, .b = -3.0, .c = -3.0, .d = -2.0};
  EXPECT_EQ(cut(-3.0), 1.0);
  EXPECT_EQ(cut(std::nextafter(-3.0, -inf)), 0.0);
  EXPECT_EQ(cut(-2.5), 0.5);
  const Trapezoid right_cut{.a = 2.0, .b = 3.0, .c = 3.0, .d = 3.0};
  EXPECT_EQ(right_cut(3.0), 1.0);
  EXPECT_EQ(right_cut(std::nextafter(3.0, inf)), 0.0);
  EXPECT_EQ(right_cut(2.25), 0.25);
  EXPECT_EQ(left_shoulder(1.0, 1.0)(1.0), 1.0);
  EXPECT_EQ(left_shoulder(1.0, 1.0)(std::nextafter(1.0, inf)), 0.0);
  EXPECT_EQ(right_shoulder(1.0, 1.0)(1.0), 1.0);
  EXPECT_EQ(right_shoulder(1.0, 1.0)(std::nextafter(1.0, -inf)), 0.0);
}

TEST(Trapezoid, NanIsAMemberOfNothing) {
  EXPECT_EQ(triangle(-1.0, 0.0, 1.0)(nan), 0.0);
  EXPECT_EQ(left_shoulder(0.0, 1.0)(nan), 0.0);
  EXPECT_EQ(right_shoulder(0.0, 1.0)(nan), 0.0);
}

TEST(Trapezoid, ConstructorsRejectDisorderedOrNonFiniteCornersAndQuoteThem) {
  EXPECT_THAT(input_error_of([] { (void)triangle(1.0, 0.0, 2.0); }),
              AllOf(HasSubstr("triangle"), HasSubstr("left_foot <= peak <= right_foot"),
                    HasSubstr("{1, 0, 0, 2}")));
  EXPECT_THAT(input_error_of([] { (void)triangle(0.0, 0.0, 0.0); }), HasSubstr("{0, 0, 0, 0}"));
  EXPECT_THAT(input_error_of([] { (void)triangle(0.0, 1.0, inf); }), HasSubstr("inf"));
  EXPECT_THAT(input_error_of([] { (void)triangle(nan, 1.0, 2.0); }), HasSubstr("nan"));
  EXPECT_THAT(input_error_of([] { (void)left_shoulder(1.0, 0.5); }),
              AllOf(HasSubstr("left_shoulder"), HasSubstr("(1, 0.5)")));
  EXPECT_THAT(input_error_of([] { (void)right_shoulder(1.0, 0.5); }),
              AllOf(HasSubstr("right_shoulder"), HasSubstr("(1, 0.5)")));
  EXPECT_THAT(input_error_of([] { (void)left_shoulder(-inf, 0.0); }), HasSubstr("-inf"));
  EXPECT_NO_THROW((void)triangle(0.0, 0.0, 1.0));  // a vertical left edge is a valid triangle
}

TEST(Trapezoid, ToStringRoundTripsEveryCorner) {
  const Trapezoid t{.a = -inf, .b = -inf, .c = 0.1, .d = 1.0 / 3.0};
  const std::string text = to_string(t);
  EXPECT_EQ(text, "{-inf, -inf, 0.1, " + format_number(1.0 / 3.0) + "}");
  EXPECT_EQ(std::stod(format_number(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(format_number(-2.5), "-2.5");
}

TEST(LinguisticVariable, ValidAcceptsShouldersTrianglesAndVerticalEdges) {
  EXPECT_NO_THROW(validate(three_terms()));
  LinguisticVariable cut = three_terms();
  cut.terms[0] = {.a = -3.0, .b = -3.0, .c = -3.0, .d = 0.0};
  EXPECT_NO_THROW(validate(cut));
}

TEST(LinguisticVariable, ValidationNamesTheVariableAndTheOffendingTerm) {
  LinguisticVariable v = three_terms();
  v.terms[1] = {.a = 0.0, .b = 2.0, .c = 1.0, .d = 3.0};
  EXPECT_THAT(input_error_of([&] { validate(v); }),
              AllOf(HasSubstr("'S'"), HasSubstr("term 'Z'"), HasSubstr("a <= b <= c <= d"),
                    HasSubstr("{0, 2, 1, 3}")));

  v = three_terms();
  v.terms[2] = {.a = 1.0, .b = 1.0, .c = 1.0, .d = 1.0};
  EXPECT_THAT(input_error_of([&] { validate(v); }),
              AllOf(HasSubstr("term 'P'"), HasSubstr("a < d")));

  v = three_terms();
  v.terms[0].c = nan;
  EXPECT_THAT(input_error_of([&] { validate(v); }), AllOf(HasSubstr("term 'N'"), HasSubstr("NaN")));

  v = three_terms();
  v.terms[0] = {.a = -inf, .b = -1.0, .c = 0.0, .d = 1.0};  // an edge of zero slope
  EXPECT_THAT(input_error_of([&] { validate(v); }),
              AllOf(HasSubstr("term 'N'"), HasSubstr("b = -inf when a = -inf")));

  v = three_terms();
  v.terms[2] = {.a = 0.0, .b = 1.0, .c = 2.0, .d = inf};
  EXPECT_THAT(input_error_of([&] { validate(v); }),
              AllOf(HasSubstr("term 'P'"), HasSubstr("c = +inf when d = +inf")));

  v = three_terms();
  v.terms[1] = {.a = -inf, .b = -inf, .c = -inf, .d = 0.0};
  EXPECT_THAT(input_error_of([&] { validate(v); }),
              AllOf(HasSubstr("term 'Z'"), HasSubstr("c > -inf")));
}

TEST(LinguisticVariable, ValidationRejectsATermOutsideTheUniverse) {
  LinguisticVariable v = three_terms();
  v.terms[1] = triangle(3.0, 4.0, 5.0);  // touches the universe at a single point only
  EXPECT_THAT(input_error_of([&] { validate(v); }),
              AllOf(HasSubstr("term 'Z'"), HasSubstr("overlap the universe [-3, 3]")));
  v.terms[1] = left_shoulder(-5.0, -3.0);
  EXPECT_THAT(input_error_of([&] { validate(v); }), HasSubstr("term 'Z'"));
}

TEST(LinguisticVariable, ValidationRejectsBadNamesCountsAndUniverses) {
  LinguisticVariable v = three_terms();
  v.name.clear();
  EXPECT_THAT(input_error_of([&] { validate(v); }), HasSubstr("non-empty name"));

  v = three_terms();
  v.term_names[2] = "N";
  EXPECT_THAT(input_error_of([&] { validate(v); }), HasSubstr("term name 'N' appears twice"));

  v = three_terms();
  v.term_names[1].clear();
  EXPECT_THAT(input_error_of([&] { validate(v); }), HasSubstr("term 1 expected a non-empty name"));

  v = three_terms();
  v.term_names.pop_back();
  EXPECT_THAT(input_error_of([&] { validate(v); }), HasSubstr("2 names for 3 terms"));

  v = three_terms();
  v.terms.clear();
  v.term_names.clear();
  EXPECT_THAT(input_error_of([&] { validate(v); }), HasSubstr("at least one term"));

  v = three_terms();
  v.universe = {.min = 3.0, .max = -3.0};
  EXPECT_THAT(input_error_of([&] { validate(v); }),
              AllOf(HasSubstr("'S'"), HasSubstr("universe"), HasSubstr("[3, -3]")));
  v.universe = {.min = -inf, .max = 3.0};
  EXPECT_THAT(input_error_of([&] { validate(v); }), HasSubstr("universe"));
}

}  // namespace
}  // namespace fsmc::fuzzy
