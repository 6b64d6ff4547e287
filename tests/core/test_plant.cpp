// The third-order plant and its exact discretisation, checked against closed forms (partial
// fractions, polynomial forcing of a triple integrator) and an exponential computed here by a
// different method (Taylor series with scaling and squaring).
#include "support/input_error.hpp"
#include "fsmc/core/plant.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/LU>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>

#include "fsmc/core/errors.hpp"
#include "support/allocation_counter.hpp"

namespace fsmc {
namespace {

using test::input_error_of;

using ::testing::HasSubstr;

//! The paper's servo with the default motor parameters (see test_servo_motor.cpp for the pin).
const ThirdOrderPlant paper_servo{
    .a0 = 0.0, .a1 = 121076.01054457693, .a2 = 476.67448527495435, .b0 = 3007.476974818719};

//! b0 / ((s + 1)(s^2 + 4 s + 13)): poles -1, -2 +- 3i, a plant whose states are all of order one.
const ThirdOrderPlant moderate{.a0 = 13.0, .a1 = 17.0, .a2 = 5.0, .b0 = 2.0};

//! e^M by a truncated Taylor series on M / 2^s, squared s times: independent of Eigen's Pade.
template <int N>
Eigen::Matrix<double, N, N> taylor_exp(const Eigen::Matrix<double, N, N>& m) {
  const double norm = m.cwiseAbs().rowwise().sum().maxCoeff();
  const int s = norm > 0.25 ? static_cast<int>(std::ceil(std::log2(norm / 0.25))) : 0;
  const Eigen::Matrix<double, N, N> a = m / std::ldexp(1.0, s);
  Eigen::Matrix<double, N, N> term = Eigen::Matrix<double, N, N>::Identity();
  Eigen::Matrix<double, N, N> sum = term;
  for (int k = 1; k <= 30; ++k) {
    term = term * a / k;
    sum += term;
  }
  for (int k = 0; k < s; ++k) sum = sum * sum;
  return sum;
}

//! x(t) for x' = A x + e3 (b0 u + c0 + c1 t + c2 t^2) from x0, as one exponential of the system
//! augmented with the forcing's own generator (state f, f', f''), over the whole horizon t.
Eigen::Vector3d exact_polynomial_forcing(const ThirdOrderPlant& p, const Eigen::Vector3d& x0, double u,
                                         double c0, double c1, double c2, double t) {
  Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
  m.block<3, 3>(0, 0) = p.state_matrix();
  m(2, 3) = 1.0;  // f drives y'''
  m(3, 4) = 1.0;  // f' = f'
  m(4, 5) = 1.0;  // (f')' = f''
  Eigen::Matrix<double, 6, 1> z0;
  z0 << x0, p.b0 * u + c0, c1, 2.0 * c2;
  return (taylor_exp<6>(m * t) * z0).head<3>();
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST(ThirdOrderPlant, StateMatrixIsTheCompanionFormOfTheCharacteristicPolynomial) {
  const ThirdOrderPlant p{.a0 = 6.0, .a1 = 11.0, .a2 = 6.0, .b0 = 4.0};
  const Eigen::Matrix3d a = p.state_matrix();
  for (double s : {-5.0, -0.5, 0.0, 1.5, 7.0}) {
    const double det = (s * Eigen::Matrix3d::Identity() - a).determinant();
    EXPECT_NEAR(det, s * s * s + 6.0 * s * s + 11.0 * s + 6.0, 1e-12 * (1.0 + std::abs(s * s * s)));
  }
  EXPECT_EQ(a.row(0), Eigen::RowVector3d(0.0, 1.0, 0.0));
  EXPECT_EQ(a.row(1), Eigen::RowVector3d(0.0, 0.0, 1.0));
  EXPECT_EQ(p.input_vector(), Eigen::Vector3d(0.0, 0.0, 4.0));
}

TEST(ThirdOrderPlant, PolesOfKnownPolynomialsComeSortedByRealPart) {
  // (s + 1)(s + 2)(s + 3)
  const auto distinct = ThirdOrderPlant{.a0 = 6.0, .a1 = 11.0, .a2 = 6.0}.poles();
  EXPECT_NEAR(distinct[0].real(), -3.0, 1e-12);
  EXPECT_NEAR(distinct[1].real(), -2.0, 1e-12);
  EXPECT_NEAR(distinct[2].real(), -1.0, 1e-12);
  for (const auto& p : distinct) EXPECT_NEAR(p.imag(), 0.0, 1e-12);

  // (s + 1)(s^2 + 4 s + 13): -2 - 3i, -2 + 3i, -1
  const auto complex = moderate.poles();
  EXPECT_NEAR(std::abs(complex[0] - std::complex<double>(-2.0, -3.0)), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(complex[1] - std::complex<double>(-2.0, 3.0)), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(complex[2] - std::complex<double>(-1.0, 0.0)), 0.0, 1e-12);

  // The paper's servo: the integrator and the roots of s^2 + a2 s + a1 (complex: a2^2 < 4 a1).
  const auto servo = paper_servo.poles();
  const double re = -paper_servo.a2 / 2.0;
  const double im = std::sqrt(paper_servo.a1 - re * re);
  EXPECT_NEAR(std::abs(servo[0] - std::complex<double>(re, -im)), 0.0, 1e-9 * im);
  EXPECT_NEAR(std::abs(servo[1] - std::complex<double>(re, im)), 0.0, 1e-9 * im);
  EXPECT_NEAR(std::abs(servo[2]), 0.0, 1e-9);

  // s^3, the bare triple integrator.
  for (const auto& p : ThirdOrderPlant{}.poles()) EXPECT_NEAR(std::abs(p), 0.0, 1e-12);

  // (s + 2)^3: a triple root is ill-conditioned, found to about eps^(1/3).
  for (const auto& p : ThirdOrderPlant{.a0 = 8.0, .a1 = 12.0, .a2 = 6.0}.poles())
    EXPECT_NEAR(std::abs(p - std::complex<double>(-2.0, 0.0)), 0.0, 1e-4);
}

TEST(ThirdOrderPlant, DcGainIsB0OverA0AndInfiniteForTheIntegratingServo) {
  EXPECT_DOUBLE_EQ(moderate.dc_gain(), 2.0 / 13.0);
  EXPECT_EQ(paper_servo.dc_gain(), std::numeric_limits<double>::infinity());
  EXPECT_EQ((ThirdOrderPlant{.b0 = -1.0}).dc_gain(), -std::numeric_limits<double>::infinity());
}

TEST(ThirdOrderPlant, ToStringCarriesEveryCoefficientToFullPrecision) {
  const std::string text = paper_servo.to_string();
  ThirdOrderPlant back{};
  ASSERT_EQ(std::sscanf(text.c_str(), "ThirdOrderPlant{.a0 = %lf, .a1 = %lf, .a2 = %lf, .b0 = %lf}", &back.a0,
                        &back.a1, &back.a2, &back.b0),
            4)
      << text;
  EXPECT_EQ(back.a0, paper_servo.a0);
  EXPECT_EQ(back.a1, paper_servo.a1);
  EXPECT_EQ(back.a2, paper_servo.a2);
  EXPECT_EQ(back.b0, paper_servo.b0);
}

TEST(ThirdOrderPlant, ValidationNamesTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THAT(input_error_of([&] { validate(ThirdOrderPlant{.a0 = nan}); }), HasSubstr("plant.a0"));
  EXPECT_THAT(input_error_of([&] { validate(ThirdOrderPlant{.a1 = inf}); }), HasSubstr("plant.a1"));
  EXPECT_THAT(input_error_of([&] { validate(ThirdOrderPlant{.a2 = -inf}); }), HasSubstr("plant.a2"));
  EXPECT_THAT(input_error_of([&] { validate(ThirdOrderPlant{.b0 = 0.0}); }),
              HasSubstr("plant.b0 must be finite and non-zero"));
  EXPECT_THAT(input_error_of([&] { validate(ThirdOrderPlant{.b0 = nan}, "legs[2].plant"); }),
              HasSubstr("legs[2].plant.b0"));
  EXPECT_NO_THROW(validate(paper_servo));
}

TEST(DiscretePlant, DiscretiseRejectsABadSampleTimeOrPlant) {
  for (double h :
       {0.0, -1e-3, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    EXPECT_THAT(input_error_of([&] { (void)DiscretePlant::discretise(moderate, h); }),
                HasSubstr("sample_time_s"))
        << h;
  EXPECT_THAT(input_error_of([&] { (void)DiscretePlant::discretise(ThirdOrderPlant{.b0 = 0.0}, 1e-3); }),
              HasSubstr("plant.b0"));
  // An unstable plant over a long sample overflows exp(A h): refused, not returned as inf.
  EXPECT_THAT(input_error_of([&] { (void)DiscretePlant::discretise(ThirdOrderPlant{.a2 = -100.0}, 100.0); }),
              HasSubstr("sample_time_s"));
}

TEST(DiscretePlant, PhiEqualsTheExponentialOfAHByTaylorSeries) {
  // (Squaring loses about 2^s eps of the reference itself: past ||A h|| ~ 1e3 the 60-digit test
  // below takes over.)
  const ThirdOrderPlant plants[] = {paper_servo, moderate, ThirdOrderPlant{},
                                    ThirdOrderPlant{.a0 = -2.0, .a1 = 1.0, .a2 = 0.5}};
  for (const ThirdOrderPlant& p : plants) {
    for (double h : {1e-4, 1e-3, 5e-3, 0.1}) {
      if (h * p.a1 > 1e3) continue;
      const DiscretePlant d = DiscretePlant::discretise(p, h);
      const Eigen::Matrix3d expected = taylor_exp<3>(p.state_matrix() * h);
      EXPECT_LE((d.phi - expected).norm(), 1e-12 * expected.norm()) << p.to_string() << " h = " << h;
      EXPECT_EQ(d.sample_time_s, h);
    }
  }
}

struct ReferenceDiscretisation {
  double h;
  double phi[3][3];
  double gamma_u[3];
  double gamma_d[3][3];
};

//! The paper's servo discretised with 60 significant digits (mpmath's expm of the augmented system
//! in plain time, forcing chain f, f', f''), rounded to 17.
constexpr ReferenceDiscretisation paper_servo_references[] = {
    {1e-3,
     {{1.0, 0.0009821174871263112, 4.2501494938654586e-7},
      {0.0, 0.94854088550647174, 0.00077952370489331868},
      {0.0, -94.381620313411127, 0.57696182471682365}},
     {4.4419406848326552e-7, 0.0012782226742337799, 2.3443995937920379},
     {{6.4938015295353727e-11, 1.3329651489412948e-7, 9.5265183215918064e-5},
      {8.9831477465780357e-11, 2.8804370574371428e-7, 0.0005184871445817095},
      {-7.0729111405748418e-12, 3.6747287487021047e-9, 0.00016577137709569111}}},
    {2e-2,
     {{1.0, 0.0039233108258804689, 8.2965282329754454e-6},
      {0.0, -0.0045105398191152311, -3.1432499142228069e-5},
      {0.0, 3.805721597586811, 0.010472530530411778}},
     {0.00039933817033623343, 0.024951617631607085, -0.094532517431260054},
     {{3.1098341301657466e-8, -1.0150237273385103e-6, 5.190614674595178e-5},
      {9.7309731041549459e-8, 5.3449251122829448e-6, -0.00099633011507390424},
      {4.3737157402427415e-9, 3.9666268480310109e-6, 0.00091299146918572439}}},
};

TEST(DiscretePlant, PaperServoMatchesAHighPrecisionReferenceEntryByEntry) {
  // Entry by entry, relative to each entry: the small ones (gamma_u[0] ~ b0 h^3 / 6) are where a
  // norm-wise accurate exponential of the unbalanced A h would lose digits.
  for (const ReferenceDiscretisation& r : paper_servo_references) {
    const DiscretePlant d = DiscretePlant::discretise(paper_servo, r.h);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(d.phi(i, j), r.phi[i][j], 1e-13 * std::abs(r.phi[i][j]))
            << "h " << r.h << " phi" << i << j;
      EXPECT_NEAR(d.gamma_u(i), r.gamma_u[i], 1e-13 * std::abs(r.gamma_u[i]))
          << "h " << r.h << " gamma_u" << i;
      for (std::size_t k = 0; k < 3; ++k)
        EXPECT_NEAR(d.gamma_d[k](i), r.gamma_d[k][i], 1e-13 * std::abs(r.gamma_d[k][i]))
            << "h " << r.h << " gamma_d" << k << i;
    }
  }
}

TEST(DiscretePlant, TripleIntegratorStepResponseIsB0TCubedOverSix) {
  const double b0 = 2.5;
  const double h = 1e-3;
  const std::vector<double> y = step_response(ThirdOrderPlant{.b0 = b0}, h, 2000);
  ASSERT_EQ(y.size(), 2001u);
  EXPECT_EQ(y[0], 0.0);
  for (std::size_t k = 1; k < y.size(); ++k) {
    const double t = static_cast<double>(k) * h;
    EXPECT_NEAR(y[k], b0 * t * t * t / 6.0, 1e-12 * b0 * t * t * t / 6.0) << "k = " << k;
  }
}

TEST(DiscretePlant, StepResponseOfADoublePoleMatchesPartialFractions) {
  // b0 / (s (s + p)^2), step: Y = b0 / (s^2 (s + p)^2)
  //   = b0 [-2/p^3 / s + 1/p^2 / s^2 + 2/p^3 / (s + p) + 1/p^2 / (s + p)^2].
  const double p = 30.0;
  const double b0 = 5.0;
  const double h = 1e-3;
  const ThirdOrderPlant plant{.a0 = 0.0, .a1 = p * p, .a2 = 2.0 * p, .b0 = b0};
  const std::vector<double> y = step_response(plant, h, 1000, 1.5);
  const double scale = max_abs(y);
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double t = static_cast<double>(k) * h;
    const double e = std::exp(-p * t);
    const double expected =
        1.5 * b0 * (-2.0 / (p * p * p) + t / (p * p) + 2.0 / (p * p * p) * e + t / (p * p) * e);
    EXPECT_NEAR(y[k], expected, 1e-12 * scale) << "k = " << k;
  }
}

TEST(DiscretePlant, StepResponseOfADoubleIntegratorWithALagMatchesPartialFractions) {
  // b0 / (s^2 (s + p)), step: Y = b0 / (s^3 (s + p))
  //   = b0 [1/p^3 / s - 1/p^2 / s^2 + 1/p / s^3 - 1/p^3 / (s + p)].
  const double p = 12.0;
  const double b0 = 3.0;
  const double h = 2e-3;
  const ThirdOrderPlant plant{.a0 = 0.0, .a1 = 0.0, .a2 = p, .b0 = b0};
  const std::vector<double> y = step_response(plant, h, 1500);
  const double scale = max_abs(y);
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double t = static_cast<double>(k) * h;
    const double expected =
        b0 * (1.0 / (p * p * p) - t / (p * p) + t * t / (2.0 * p) - std::exp(-p * t) / (p * p * p));
    EXPECT_NEAR(y[k], expected, 1e-12 * scale) << "k = " << k;
  }
}

TEST(DiscretePlant, StepResponseOfATriplePoleMatchesPartialFractionsAndSettlesOnTheDcGain) {
  // b0 / (s + p)^3, step: y = b0/p^3 [1 - e^{-p t} (1 + p t + (p t)^2 / 2)].
  const double p = 8.0;
  const double b0 = 4.0;
  const double h = 1e-2;
  const ThirdOrderPlant plant{.a0 = p * p * p, .a1 = 3.0 * p * p, .a2 = 3.0 * p, .b0 = b0};
  const std::vector<double> y = step_response(plant, h, 500);
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double pt = p * static_cast<double>(k) * h;
    const double expected = b0 / (p * p * p) * (1.0 - std::exp(-pt) * (1.0 + pt + pt * pt / 2.0));
    EXPECT_NEAR(y[k], expected, 1e-12 * plant.dc_gain()) << "k = " << k;
  }
  EXPECT_NEAR(y.back(), plant.dc_gain(), 1e-12 * plant.dc_gain());
}

struct PolynomialCase {
  const char* name;
  double c0, c1, c2;  // d(t) = c0 + c1 t + c2 t^2
};

constexpr PolynomialCase polynomial_cases[] = {
    {"constant", 40.0, 0.0, 0.0}, {"linear", -3.0, 25.0, 0.0}, {"quadratic", 7.0, -12.0, 30.0}};

//! Steps n samples of h with u held and d sampled at t, t + h/2, t + h.
Eigen::Vector3d run(const DiscretePlant& d, Eigen::Vector3d x, double u, const PolynomialCase& c, int n) {
  const auto f = [&](double t) { return c.c0 + c.c1 * t + c.c2 * t * t; };
  const double h = d.sample_time_s;
  for (int k = 0; k < n; ++k) {
    const double t = k * h;
    x = d.step(x, u, f(t), f(t + 0.5 * h), f(t + h));
  }
  return x;
}

TEST(DiscretePlant, PolynomialDisturbanceOnATripleIntegratorMatchesTheClosedForm) {
  // y''' = b0 u + c0 + c1 t + c2 t^2 integrates to a polynomial of degree five.
  const double b0 = 2.0, u = 0.75, h = 1e-2;
  const int n = 300;
  const Eigen::Vector3d x0(0.3, -1.2, 2.0);
  const DiscretePlant d = DiscretePlant::discretise(ThirdOrderPlant{.b0 = b0}, h);
  for (const PolynomialCase& c : polynomial_cases) {
    const double t = n * h;
    const double f0 = b0 * u + c.c0;
    const Eigen::Vector3d expected(
        x0(0) + x0(1) * t + x0(2) * t * t / 2 + f0 * t * t * t / 6 + c.c1 * std::pow(t, 4) / 24 +
            c.c2 * std::pow(t, 5) / 60,
        x0(1) + x0(2) * t + f0 * t * t / 2 + c.c1 * t * t * t / 6 + c.c2 * std::pow(t, 4) / 12,
        x0(2) + f0 * t + c.c1 * t * t / 2 + c.c2 * t * t * t / 3);
    const Eigen::Vector3d x = run(d, x0, u, c, n);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(x(i), expected(i), 1e-12 * std::abs(expected(i))) << c.name << " x" << i;
  }
}

TEST(DiscretePlant, PolynomialDisturbanceMatchesTheExactSolutionOfADampedPlant) {
  const double u = -0.4, h = 5e-3;
  const int n = 400;
  const Eigen::Vector3d x0(1.0, 0.5, -2.0);
  const DiscretePlant d = DiscretePlant::discretise(moderate, h);
  for (const PolynomialCase& c : polynomial_cases) {
    const Eigen::Vector3d expected = exact_polynomial_forcing(moderate, x0, u, c.c0, c.c1, c.c2, n * h);
    const Eigen::Vector3d x = run(d, x0, u, c, n);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(x(i), expected(i), 1e-12 * std::abs(expected(i))) << c.name << " x" << i;
  }
}

TEST(DiscretePlant, PolynomialDisturbanceOnThePaperServoMatchesTheExactSolution) {
  // The stiff case the toolkit runs: a1 h = 121 at 1 kHz.
  const double u = 0.2, h = 1e-3;
  const int n = 200;
  const Eigen::Vector3d x0(0.1, 0.02, -3.0);
  const DiscretePlant d = DiscretePlant::discretise(paper_servo, h);
  const PolynomialCase load{"quadratic", 800.0, -2000.0, 5e4};
  const Eigen::Vector3d expected =
      exact_polynomial_forcing(paper_servo, x0, u, load.c0, load.c1, load.c2, n * h);
  const Eigen::Vector3d x = run(d, x0, u, load, n);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(x(i), expected(i), 1e-10 * std::abs(expected(i))) << "x" << i;
}

TEST(DiscretePlant, SinusoidalDisturbanceConvergesAtFourthOrderInTheSampleTime) {
  // The quadratic through three samples misses d by O(h^3) within a sample; against the
  // integrating kernel the local error is O(h^5), so the global error falls 16x per halving.
  const double omega = 2.0 * std::numbers::pi * 1.5;
  const double horizon = 2.0;
  // Exact: the plant driven by the oscillator (s, c)' = omega (c, -s), s = sin(omega t).
  Eigen::Matrix<double, 5, 5> m = Eigen::Matrix<double, 5, 5>::Zero();
  m.block<3, 3>(0, 0) = moderate.state_matrix();
  m(2, 3) = 1.0;
  m(3, 4) = omega;
  m(4, 3) = -omega;
  Eigen::Matrix<double, 5, 1> z0;
  z0 << 0.0, 0.0, 0.0, 0.0, 1.0;
  const Eigen::Vector3d exact = (taylor_exp<5>(m * horizon) * z0).head<3>();

  std::vector<double> errors;
  for (int n : {25, 50, 100, 200}) {
    const DiscretePlant d = DiscretePlant::discretise(moderate, horizon / n);
    const double h = d.sample_time_s;
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int k = 0; k < n; ++k) {
      const double t = k * h;
      x = d.step(x, 0.0, std::sin(omega * t), std::sin(omega * (t + 0.5 * h)), std::sin(omega * (t + h)));
    }
    errors.push_back((x - exact).norm());
  }
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
    const double order = std::log2(errors[i] / errors[i + 1]);
    EXPECT_NEAR(order, 4.0, 0.15) << "from error " << errors[i] << " to " << errors[i + 1];
  }
  EXPECT_LT(errors.back(), 1e-7 * exact.norm());
}

TEST(DiscretePlant, StepAllocatesNothing) {
  const DiscretePlant d = DiscretePlant::discretise(paper_servo, 1e-3);
  Eigen::Vector3d x(0.1, 0.0, 0.0);
  test::AllocationCounter counter;
  for (int k = 0; k < 1000; ++k) x = d.step(x, 0.5, 100.0, 120.0, 140.0);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(x.allFinite());
}

}  // namespace
}  // namespace fsmc
