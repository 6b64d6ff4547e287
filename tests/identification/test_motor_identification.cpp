// From the motor's parameters: with the extras off the full-order model is linear and the fits
// must equal the formula; with viscous friction it is still linear, of a transfer function known
// in closed form from its state-space model, which the fits must equal instead; with a voltage
// limit nothing is exact, but the fitted plant must reproduce the record better than the formula.
#include "fsmc/identification/motor_identification.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "identification_fixture.hpp"
#include "support/input_error.hpp"

namespace fsmc::identification {
namespace {

using ::testing::HasSubstr;
using test::input_error_of;
using test::relative_error;

void expect_equal_plants(const ThirdOrderPlant& fit, const ThirdOrderPlant& expected, double tolerance) {
  EXPECT_LT(relative_error(fit.a1, expected.a1), tolerance) << fit.to_string();
  EXPECT_LT(relative_error(fit.a2, expected.a2), tolerance) << fit.to_string();
  EXPECT_LT(relative_error(fit.b0, expected.b0), tolerance) << fit.to_string();
  EXPECT_EQ(fit.a0, 0.0);
}

TEST(MotorIdentification, ExtrasOffTheFitsEqualTheFormula) {
  for (const bool from_formula : {true, false}) {
    MotorExperimentOptions options;
    options.start_from_formula = from_formula;
    const MotorIdentification m = identify_motor(ServoMotorParameters{}, {}, options);
    EXPECT_EQ(m.formula.a1, reduced_plant(ServoMotorParameters{}).a1);
    ASSERT_EQ(m.fits.size(), 2u);
    for (const MotorExperimentFit& f : m.fits) {
      ASSERT_TRUE(f.result.converged()) << f.experiment << ": " << f.result.message;
      expect_equal_plants(f.result.plant(), m.formula, 1e-6);
      EXPECT_GT(f.formula_fit_percent, 99.999);
      EXPECT_GT(f.result.fit_percent, 99.999);
    }
    EXPECT_EQ(m.fits[0].experiment, "step");
    EXPECT_EQ(m.fits[1].experiment, "prbs");
  }
}

//! The transfer function C (sI - A)^-1 B of the motor's linear model, as a0..b0: the
//! characteristic polynomial's coefficients and the Markov parameter C A^2 B (relative degree 3).
ThirdOrderPlant transfer_function(const StateSpace& m) {
  const Eigen::Matrix3d& a = m.a;
  const double trace = a.trace();
  const double minors = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0) + a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0) +
                        a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1);
  return {.a0 = -a.determinant(), .a1 = minors, .a2 = -trace, .b0 = (m.c * a * a * m.b)(0)};
}

TEST(MotorIdentification, ViscousFrictionGivesTheLinearModelsTransferFunction) {
  const MotorExtras friction{.viscous_friction = 0.8};
  const ThirdOrderPlant expected = transfer_function(FullOrderMotor(ServoMotorParameters{}, friction).linear_model());
  ASSERT_NEAR(expected.a0, 0.0, 1e-6);
  const MotorIdentification m = identify_motor(ServoMotorParameters{}, friction);
  for (const MotorExperimentFit& f : m.fits) {
    ASSERT_TRUE(f.result.converged()) << f.result.message;
    expect_equal_plants(f.result.plant(), {.a1 = expected.a1, .a2 = expected.a2, .b0 = expected.b0}, 1e-6);
    // And the formula, which leaves friction out, is measurably off.
    EXPECT_GT(relative_error(m.formula.a1, f.result.plant().a1), 1e-3);
  }
}

TEST(MotorIdentification, WithAVoltageLimitTheFitBeatsTheFormula) {
  const MotorIdentification m = identify_motor(ServoMotorParameters{}, {.voltage_limit_v = 300.0});
  for (const MotorExperimentFit& f : m.fits) {
    ASSERT_TRUE(f.result.converged()) << f.result.message;
    EXPECT_GE(f.result.fit_percent, f.formula_fit_percent - 1e-9) << f.experiment;
  }
  const std::string report = m.brief_report();
  EXPECT_THAT(report, HasSubstr("formula"));
  EXPECT_THAT(report, HasSubstr("extras on"));
}

TEST(MotorIdentification, RecordIsTheFullOrderModelsWithTheAskedNoise) {
  const FullOrderMotor motor(ServoMotorParameters{});
  const ExperimentPlan clean = test::unit_step_plan(0.0);
  const SampledRecord d = simulate_motor_experiment(motor, clean, 1);
  const std::vector<double> exact = simulate_output(test::paper_plant(), 1e-3, d.u);
  for (std::size_t k = 0; k < d.size(); ++k) EXPECT_NEAR(d.y[k], exact[k], 1e-9 * test::peak(exact));
  const SampledRecord noisy = simulate_motor_experiment(motor, test::unit_step_plan(0.01), 1);
  double sum = 0.0;
  for (std::size_t k = 0; k < d.size(); ++k) sum += (noisy.y[k] - d.y[k]) * (noisy.y[k] - d.y[k]);
  const double sigma = std::sqrt(sum / static_cast<double>(d.size()));
  EXPECT_NEAR(sigma, 0.01 * test::peak(d.y), 0.1 * 0.01 * test::peak(d.y));
  EXPECT_THAT(input_error_of([&] { (void)simulate_motor_experiment(motor, clean, 1, 0); }), HasSubstr("substeps"));
}

TEST(MotorIdentification, RefusesABadMotor) {
  ServoMotorParameters bad;
  bad.l_p = -1.0;
  EXPECT_THAT(input_error_of([&] { (void)identify_motor(bad); }), HasSubstr("motor.l_p"));
}

}  // namespace
}  // namespace fsmc::identification
