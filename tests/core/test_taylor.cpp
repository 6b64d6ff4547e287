// Taylor arithmetic against closed forms, and the functions against their own derivative laws.
#include "fsmc/core/taylor.hpp"

#include <cmath>
#include <numbers>
#include <type_traits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fsmc/core/errors.hpp"

namespace fsmc {
namespace {

using ::testing::HasSubstr;

constexpr double pi = std::numbers::pi;

//! A series with no special structure, so that every term of every recurrence is exercised.
template <int N>
Taylor<N> generic_series(double c0, double scale) {
  Taylor<N> a;
  a.c[0] = c0;
  for (int k = 1; k <= N; ++k) a.c[k] = scale * std::sin(1.3 * k + 0.4) / k;
  return a;
}

//! The series of f' (order N-1) from that of f: (f')_k = (k+1) f_{k+1}.
template <int N>
Taylor<N - 1> derivative_series(const Taylor<N>& f) {
  Taylor<N - 1> d;
  for (int k = 0; k < N; ++k) d.c[k] = (k + 1) * f.c[k + 1];
  return d;
}

//! The first N coefficients of a series of order N.
template <int N>
Taylor<N - 1> truncate(const Taylor<N>& f) {
  Taylor<N - 1> t;
  for (int k = 0; k < N; ++k) t.c[k] = f.c[k];
  return t;
}

template <int N>
void expect_series_near(const Taylor<N>& actual, const Taylor<N>& expected, double tolerance) {
  for (int k = 0; k <= N; ++k) {
    EXPECT_NEAR(actual.c[k], expected.c[k], tolerance) << "coefficient " << k;
  }
}

TEST(Taylor, VariableAndConstantHaveTheSeriesOfTAndOfANumber) {
  const auto t = Taylor<3>::variable(2.5);
  EXPECT_EQ(t.c, (std::array<double, 4>{2.5, 1.0, 0.0, 0.0}));
  const auto k = Taylor<3>::constant(-4.0);
  EXPECT_EQ(k.c, (std::array<double, 4>{-4.0, 0.0, 0.0, 0.0}));
  EXPECT_EQ(Taylor<0>::variable(1.5).c, (std::array<double, 1>{1.5}));
  static_assert(std::is_trivially_copyable_v<Taylor<3>>, "a Taylor series is a plain value");
}

TEST(Taylor, DerivativeIsTheFactorialTimesTheCoefficient) {
  const Taylor<4> a{{1.0, 2.0, 3.0, 4.0, 5.0}};
  EXPECT_EQ(a.value(), 1.0);
  EXPECT_EQ(a.derivative(0), 1.0);
  EXPECT_EQ(a.derivative(1), 2.0);
  EXPECT_EQ(a.derivative(2), 6.0);
  EXPECT_EQ(a.derivative(3), 24.0);
  EXPECT_EQ(a.derivative(4), 120.0);
}

TEST(Taylor, DerivativeOutsideTheOrderThrows) {
  const auto t = Taylor<3>::variable(0.0);
  EXPECT_THROW((void)t.derivative(4), InputError);
  EXPECT_THROW((void)t.derivative(-1), InputError);
  try {
    (void)t.derivative(4);
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("k = 4 is outside 0..3"));
  }
}

TEST(Taylor, ProductOfVariablesGivesThePowerRule) {
  // t^3 at t0 = 2: 8, 3 t^2 = 12, 6 t = 12, 6, 0.
  const auto t = Taylor<4>::variable(2.0);
  const Taylor<4> cube = t * t * t;
  EXPECT_EQ(cube.derivative(0), 8.0);
  EXPECT_EQ(cube.derivative(1), 12.0);
  EXPECT_EQ(cube.derivative(2), 12.0);
  EXPECT_EQ(cube.derivative(3), 6.0);
  EXPECT_EQ(cube.derivative(4), 0.0);
}

TEST(Taylor, LinearOperationsWithDoublesMatchTheirSeriesForms) {
  const auto a = generic_series<4>(0.7, 1.0);
  const auto two = Taylor<4>::constant(2.0);
  EXPECT_EQ((a + 2.0).c, (a + two).c);
  EXPECT_EQ((2.0 + a).c, (two + a).c);
  EXPECT_EQ((a - 2.0).c, (a - two).c);
  EXPECT_EQ((2.0 - a).c, (two - a).c);
  EXPECT_EQ((a * 2.0).c, (a * two).c);
  EXPECT_EQ((2.0 * a).c, (two * a).c);
  expect_series_near(a / 2.0, a / two, 1e-16);
  expect_series_near(2.0 / a, two / a, 1e-16);
  expect_series_near(-a + a, Taylor<4>{}, 0.0);
}

TEST(Taylor, ReciprocalMatchesItsClosedFormDerivatives) {
  // d^k/dt^k 1/(1 + t) = (-1)^k k! / (1 + t)^(k+1).
  const double t0 = 0.5;
  const Taylor<6> q = 1.0 / (1.0 + Taylor<6>::variable(t0));
  double factorial = 1.0;
  for (int k = 0; k <= 6; ++k) {
    if (k > 0) factorial *= k;
    const double expected = (k % 2 == 0 ? 1.0 : -1.0) * factorial / std::pow(1.0 + t0, k + 1);
    EXPECT_NEAR(q.derivative(k), expected, 1e-13 * std::abs(expected)) << "k = " << k;
  }
}

TEST(Taylor, QuotientTimesDivisorIsTheDividendToAllOrders) {
  const auto a = generic_series<6>(0.3, 2.0);
  const auto b = generic_series<6>(-1.7, 0.8);
  expect_series_near((a / b) * b, a, 1e-14);
}

TEST(Taylor, SqrtSquaredIsTheArgumentToAllOrders) {
  const auto a = generic_series<7>(2.0, 1.5);
  const Taylor<7> s = sqrt(a);
  expect_series_near(s * s, a, 1e-14);
}

TEST(Taylor, SqrtOfTheVariableFollowsThePowerRule) {
  // d^k t^(1/2) = (1/2)(1/2 - 1)...(1/2 - k + 1) t^(1/2 - k), at t0 = 4.
  const double t0 = 4.0;
  const Taylor<5> s = sqrt(Taylor<5>::variable(t0));
  double falling = 1.0;
  for (int k = 0; k <= 5; ++k) {
    const double expected = falling * std::pow(t0, 0.5 - k);
    EXPECT_NEAR(s.derivative(k), expected, 1e-15 * std::max(1.0, std::abs(expected)));
    falling *= 0.5 - k;
  }
}

TEST(Taylor, SinSquaredPlusCosSquaredIsOneToAllOrders) {
  const auto a = generic_series<8>(0.9, 3.0);
  const auto [s, c] = sin_cos(a);
  Taylor<8> one = Taylor<8>::constant(1.0);
  expect_series_near(s * s + c * c, one, 1e-13);
  EXPECT_EQ(sin(a).c, s.c);
  EXPECT_EQ(cos(a).c, c.c);
}

TEST(Taylor, SinAndCosOfAScaledVariableCycleThroughTheirDerivatives) {
  // d^k sin(w t) = w^k sin(w t + k pi/2), d^k cos(w t) = w^k cos(w t + k pi/2).
  const double w = 3.0;
  const double t0 = 0.7;
  const auto [s, c] = sin_cos(w * Taylor<6>::variable(t0));
  for (int k = 0; k <= 6; ++k) {
    const double scale = std::pow(w, k);
    EXPECT_NEAR(s.derivative(k), scale * std::sin(w * t0 + k * pi / 2), 1e-13 * scale);
    EXPECT_NEAR(c.derivative(k), scale * std::cos(w * t0 + k * pi / 2), 1e-13 * scale);
  }
}

TEST(Taylor, Atan2SatisfiesItsDerivativeFormula) {
  // theta' = (x y' - y x') / (x^2 + y^2), evaluated on series one order lower; all quadrants.
  for (const double x0 : {1.2, -0.8}) {
    for (const double y0 : {0.5, -1.4}) {
      const auto x = generic_series<6>(x0, 0.9);
      const auto y = generic_series<6>(y0, -1.3);
      const Taylor<6> theta = atan2(y, x);
      const Taylor<5> xl = truncate(x);
      const Taylor<5> yl = truncate(y);
      const Taylor<5> expected =
          (xl * derivative_series(y) - yl * derivative_series(x)) / (xl * xl + yl * yl);
      expect_series_near(derivative_series(theta), expected, 1e-13);
      EXPECT_EQ(theta.c[0], std::atan2(y0, x0));
    }
  }
}

TEST(Taylor, Atan2RoundTripsThroughRadiusSinAndCos) {
  for (const double x0 : {0.6, -2.0}) {
    for (const double y0 : {1.1, -0.3}) {
      const auto x = generic_series<6>(x0, 0.5);
      const auto y = generic_series<6>(y0, 0.7);
      const Taylor<6> r = sqrt(x * x + y * y);
      const auto [s, c] = sin_cos(atan2(y, x));
      expect_series_near(r * c, x, 1e-13);
      expect_series_near(r * s, y, 1e-13);
    }
  }
}

TEST(Taylor, Atan2OfALineIsTheArctangentSeries) {
  // atan(t) = t - t^3/3 + t^5/5 - t^7/7 around 0.
  const Taylor<7> theta = atan2(Taylor<7>::variable(0.0), Taylor<7>::constant(1.0));
  const Taylor<7> expected{{0.0, 1.0, 0.0, -1.0 / 3, 0.0, 1.0 / 5, 0.0, -1.0 / 7}};
  expect_series_near(theta, expected, 1e-16);
}

TEST(Taylor, Atan2OfSinAndCosOfTheVariableIsTheVariable) {
  // In the second quadrant, where atan2 alone knows the angle.
  const auto t = Taylor<5>::variable(2.5);
  const auto [s, c] = sin_cos(t);
  expect_series_near(atan2(s, c), t, 1e-14);
}

TEST(Taylor, AcosSatisfiesItsDerivativeFormulaAndInvertsCos) {
  const auto a = generic_series<6>(0.35, 0.4);
  const Taylor<6> theta = acos(a);
  // theta' = -a' / sqrt(1 - a^2).
  const Taylor<5> al = truncate(a);
  const Taylor<5> expected = -derivative_series(a) / sqrt(1.0 - al * al);
  expect_series_near(derivative_series(theta), expected, 1e-13);
  expect_series_near(cos(theta), a, 1e-14);
}

TEST(Taylor, AcosOfTheVariableIsTheArccosineSeries) {
  // acos(t) = pi/2 - t - t^3/6 - 3 t^5/40 around 0.
  const Taylor<5> theta = acos(Taylor<5>::variable(0.0));
  const Taylor<5> expected{{pi / 2, -1.0, 0.0, -1.0 / 6, 0.0, -3.0 / 40}};
  expect_series_near(theta, expected, 1e-16);
}

TEST(Taylor, OrderZeroIsPlainDoubleArithmetic) {
  const auto x = Taylor<0>::constant(-0.8);
  const auto y = Taylor<0>::constant(0.3);
  EXPECT_EQ(sqrt(x * x).c[0], std::sqrt(-0.8 * -0.8));
  EXPECT_EQ(atan2(y, x).c[0], std::atan2(0.3, -0.8));
  EXPECT_EQ(acos(y).c[0], std::acos(0.3));
  EXPECT_EQ((y / x).c[0], 0.3 / -0.8);
  EXPECT_EQ(sin(x).c[0], std::sin(-0.8));
}

}  // namespace
}  // namespace fsmc
