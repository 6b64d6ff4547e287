// The servo motor: the reduced plant's formulas checked against the full-order linear model's own
// transfer function, the full-order simulation against the exact discretisation, and the extras
// (voltage limit, friction) against what they must do physically, steady states in closed form.
#include "support/input_error.hpp"
#include "fsmc/core/servo_motor.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/ode_sample.hpp"
#include "support/allocation_counter.hpp"

namespace fsmc {
namespace {

using test::input_error_of;

using ::testing::HasSubstr;

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

//! The reduced plant's response to the same held samples, by its exact discretisation.
std::vector<Eigen::Vector3d> reduced_states(const ThirdOrderPlant& plant, const std::vector<double>& u,
                                            double h) {
  const DiscretePlant d = DiscretePlant::discretise(plant, h);
  std::vector<Eigen::Vector3d> x{Eigen::Vector3d::Zero()};
  for (double uk : u) x.push_back(d.step(x.back(), uk, 0.0, 0.0, 0.0));
  return x;
}

//! +-1 V pseudo-random binary sequence (7-bit maximal LFSR, x^7 + x^6 + 1), each bit held `hold` samples.
std::vector<double> prbs(std::size_t n, std::size_t hold) {
  std::vector<double> u;
  unsigned state = 0x5b;
  while (u.size() < n) {
    const unsigned bit = ((state >> 6) ^ (state >> 5)) & 1u;
    state = ((state << 1) | bit) & 0x7fu;
    for (std::size_t k = 0; k < hold && u.size() < n; ++k) u.push_back(bit ? 1.0 : -1.0);
  }
  return u;
}

TEST(ServoMotor, PaperParametersGiveThePinnedCoefficients) {
  const ServoMotorParameters p;
  const ThirdOrderPlant plant = reduced_plant(p);
  EXPECT_NEAR(plant.b0, 3007.48, 5e-6 * 3007.48);
  EXPECT_NEAR(plant.a2, 476.674, 5e-6 * 476.674);
  EXPECT_NEAR(plant.a1, 121076.0, 5e-6 * 121076.0);
  EXPECT_EQ(plant.a0, 0.0);
}

TEST(ServoMotor, TotalInertiaAddsTheLoadReflectedThroughTheGear) {
  const ServoMotorParameters p;
  EXPECT_DOUBLE_EQ(p.total_inertia(), 0.39 + 0.1 / 1600.0);
  EXPECT_DOUBLE_EQ((ServoMotorParameters{.gear_ratio = 2.0, .j_load = 0.8}).total_inertia(), 0.39 + 0.2);
}

TEST(ServoMotor, ReducedPlantIsTheTransferFunctionOfTheFullOrderLinearModel) {
  // For x' = A x + B u, y = C x: det(sI - A) = s^3 - tr(A) s^2 + (tr(A)^2 - tr(A^2))/2 s - det(A)
  // and, the relative degree being three (C B = C A B = 0), the numerator is C A^2 B.
  std::mt19937_64 random(7);
  const auto around = [&](double nominal) {
    return nominal * std::uniform_real_distribution<double>(0.5, 2.0)(random);
  };
  std::vector<ServoMotorParameters> cases{ServoMotorParameters{}};
  for (int k = 0; k < 20; ++k)
    cases.push_back({.k_pre = around(88.0),
                     .k_i = around(2.2),
                     .k_a = around(6.0),
                     .k_tp = around(3.41),
                     .l_p = around(0.03837),
                     .r_p = around(5.09),
                     .j_motor = around(0.39),
                     .gear_ratio = around(40.0),
                     .j_load = around(0.1),
                     .k_v = around(1.0),
                     .k_e = around(3.41)});
  for (const ServoMotorParameters& p : cases) {
    const StateSpace m = FullOrderMotor(p).linear_model();
    const ThirdOrderPlant plant = reduced_plant(p);
    const double trace = m.a.trace();
    EXPECT_NEAR(-trace, plant.a2, 1e-12 * plant.a2);
    EXPECT_NEAR((trace * trace - (m.a * m.a).trace()) / 2.0, plant.a1, 1e-12 * plant.a1);
    EXPECT_NEAR(-m.a.determinant(), plant.a0, 1e-12 * plant.a1);
    EXPECT_EQ((m.c * m.b).value(), 0.0);
    EXPECT_EQ((m.c * m.a * m.b).value(), 0.0);
    EXPECT_NEAR((m.c * m.a * m.a * m.b).value(), plant.b0, 1e-12 * plant.b0);
  }
}

TEST(ServoMotor, ViscousFrictionInTheLinearModelAddsBOverJToA2) {
  // (J s + b)(Lp s + Rp + Ka Ki) + Ktp (Ka Kpre Kv + Ke), over J Lp: the s^2 coefficient gains b / J.
  const ServoMotorParameters p;
  const double b = 0.7;
  const StateSpace m = FullOrderMotor(p, {.viscous_friction = b}).linear_model();
  EXPECT_NEAR(-m.a.trace(), reduced_plant(p).a2 + b / p.total_inertia(), 1e-12 * reduced_plant(p).a2);
}

TEST(FullOrderMotor, WithoutExtrasFollowsTheReducedPlantsExactStepResponse) {
  const ServoMotorParameters p;
  const double h = 1e-3;
  const std::vector<double> u(500, 1.0);
  const FullOrderMotor motor(p);
  const std::vector<double> y = motor.simulate(u, h);
  const std::vector<double> expected = step_response(reduced_plant(p), h, u.size());
  ASSERT_EQ(y.size(), u.size() + 1);
  const double peak = max_abs(expected);
  for (std::size_t k = 0; k < y.size(); ++k) EXPECT_NEAR(y[k], expected[k], 1e-9 * peak) << "k = " << k;
}

TEST(FullOrderMotor, WithoutExtrasFollowsTheReducedPlantOnAPrbsInStateAsWellAsOutput) {
  const ServoMotorParameters p;
  const double h = 1e-3;
  const std::vector<double> u = prbs(1000, 8);
  const FullOrderMotor motor(p);
  const std::vector<Eigen::Vector3d> expected = reduced_states(reduced_plant(p), u, h);
  Eigen::Vector3d peak = Eigen::Vector3d::Zero();
  for (const auto& x : expected) peak = peak.cwiseMax(x.cwiseAbs());

  // The output at the default 20 RK4 sub-steps (5e-5 s against poles at |s| = 348 rad/s).
  const std::vector<double> y = motor.simulate(u, h);
  ASSERT_EQ(y.size(), expected.size());
  for (std::size_t k = 0; k < y.size(); ++k) EXPECT_NEAR(y[k], expected[k](0), 1e-9 * peak(0)) << "k = " << k;

  // y' and y'' see RK4's local error undamped by the integrator: twice the sub-steps, 16x less.
  const std::vector<Eigen::Vector3d> states = motor.simulate_states(u, h, 40);
  ASSERT_EQ(states.size(), expected.size());
  for (std::size_t k = 0; k < states.size(); ++k) {
    // (y, w, I) mapped to (y, y', y'') must be the reduced plant's state.
    const Eigen::Vector3d x = motor.output_state(states[k]);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(x(i), expected[k](i), 1e-9 * peak(i)) << "k = " << k << " x" << i;
  }
}

TEST(FullOrderMotor, VoltageLimitMakesTheResponseSlowerAndNeverFaster) {
  const ServoMotorParameters p;
  const double limit = 50.0;  // the unlimited amplifier asks for Ka Kpre u = 528 V at the start
  const FullOrderMotor unlimited(p);
  const FullOrderMotor limited(p, {.voltage_limit_v = limit});
  const std::vector<double> u(400, 1.0);
  const std::vector<Eigen::Vector3d> xs = unlimited.simulate_states(u, 1e-3);
  const std::vector<Eigen::Vector3d> xl = limited.simulate_states(u, 1e-3);
  const double peak = std::abs(xs.back()(0));
  for (std::size_t k = 0; k < xs.size(); ++k) {
    EXPECT_LE(xl[k](0), xs[k](0) + 1e-12 * peak) << "k = " << k;
    EXPECT_LE(std::abs(limited.amplifier_voltage(xl[k], 1.0)), limit);
  }
  EXPECT_LT(xl.back()(0), xs.back()(0) - 1e-3 * peak);
  EXPECT_GT(std::abs(unlimited.amplifier_voltage(Eigen::Vector3d::Zero(), 1.0)), limit);
}

TEST(FullOrderMotor, FrictionLowersTheSteadySpeedToItsClosedForm) {
  // Steady state: I' = 0 gives v = Rp I + Ke w, w' = 0 gives Ktp I = b w + Tc (w >> smoothing), so
  //   Ka Kpre u = w (Ka Kpre Kv + Ke) + (Rp + Ka Ki) I.
  const ServoMotorParameters p;
  const double u = 2.0;
  const auto steady_speed = [&](double b, double tc) {
    const double r = p.r_p + p.k_a * p.k_i;
    return (p.k_a * p.k_pre * u - r * tc / p.k_tp) / (p.k_a * p.k_pre * p.k_v + p.k_e + r * b / p.k_tp);
  };
  const std::vector<double> input(600, u);  // the mechanical poles settle in ~20 ms
  const double w_free = FullOrderMotor(p).simulate_states(input, 1e-3).back()(1);
  const double w_viscous =
      FullOrderMotor(p, {.viscous_friction = 2.0}).simulate_states(input, 1e-3).back()(1);
  const double w_coulomb =
      FullOrderMotor(p, {.coulomb_friction = 5.0}).simulate_states(input, 1e-3).back()(1);
  EXPECT_NEAR(w_free, steady_speed(0.0, 0.0), 1e-9 * w_free);
  EXPECT_NEAR(w_viscous, steady_speed(2.0, 0.0), 1e-9 * w_free);
  EXPECT_NEAR(w_coulomb, steady_speed(0.0, 5.0), 1e-9 * w_free);
  EXPECT_LT(w_viscous, w_free - 1e-3 * w_free);
  EXPECT_LT(w_coulomb, w_free - 1e-3 * w_free);
}

TEST(FullOrderMotor, LoadTorqueDeceleratesTheShaftByTorqueOverInertia) {
  const ServoMotorParameters p;
  const FullOrderMotor motor(p);
  const Eigen::Vector3d state(0.1, 2.0, 0.5);
  const Eigen::Vector3d dx0 = motor.derivative(state, 0.3);
  const Eigen::Vector3d dx1 = motor.derivative(state, 0.3, 4.0);
  EXPECT_NEAR(dx0(1) - dx1(1), 4.0 / p.total_inertia(), 1e-12);
  EXPECT_EQ(dx0(0), dx1(0));
  EXPECT_EQ(dx0(2), dx1(2));
  EXPECT_DOUBLE_EQ(dx0(0), 2.0 / p.gear_ratio);
}

TEST(FullOrderMotor, StepAllocatesNothing) {
  const FullOrderMotor motor(ServoMotorParameters{}, {.voltage_limit_v = 100.0, .coulomb_friction = 1.0});
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  test::AllocationCounter counter;
  for (int k = 0; k < 200; ++k) x = motor.step(x, 1.0, 1e-3, 20, 0.5);
  const Eigen::Vector3d y = motor.output_state(x, 0.5);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(y.allFinite());
}

// ---- the motor truth: advance() over one sample with the error-controlled integrator ------------

//! The sample's disturbance, in V: a 7 Hz sinusoid of 0.2 V sampled at the sample's start, middle
//! and end, as the truths receive it.
SampleInput sinusoid_input(double u, double t, double h) {
  const auto d = [](double time) { return 0.2 * std::sin(2.0 * M_PI * 7.0 * time); };
  return {.u = u, .d_start = d(t), .d_mid = d(t + h / 2.0), .d_end = d(t + h)};
}

TEST(MotorTruth, WithoutExtrasEqualsTheReducedPlantsExactDiscretisation) {
  // With no extras the motor is linear: its state mapped to (y, y', y'') must be the reduced
  // plant's, stepped by the matrix exponential with d = b0 * (the volts at the amplifier).
  const ServoMotorParameters p;
  const double h = 1e-3;
  const FullOrderMotor motor(p);
  const ThirdOrderPlant plant = reduced_plant(p);
  const DiscretePlant exact = DiscretePlant::discretise(plant, h);
  const std::vector<double> u = prbs(1500, 8);
  Eigen::Vector3d x_motor = Eigen::Vector3d::Zero();
  Eigen::Vector3d x_plant = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> motor_states{motor.output_state(x_motor)};
  std::vector<Eigen::Vector3d> plant_states{x_plant};
  for (std::size_t k = 0; k < u.size(); ++k) {
    const SampleInput in = sinusoid_input(u[k], static_cast<double>(k) * h, h);
    x_motor = motor.advance(x_motor, in, h);
    x_plant = exact.step(x_plant, in.u, plant.b0 * in.d_start, plant.b0 * in.d_mid, plant.b0 * in.d_end);
    motor_states.push_back(motor.output_state(x_motor));
    plant_states.push_back(x_plant);
  }
  Eigen::Vector3d peak = Eigen::Vector3d::Zero();
  for (const auto& x : plant_states) peak = peak.cwiseMax(x.cwiseAbs());
  for (std::size_t k = 0; k < motor_states.size(); ++k)
    for (int i = 0; i < 3; ++i)
      ASSERT_NEAR(motor_states[k](i), plant_states[k](i), 1e-9 * peak(i)) << "k = " << k << " x" << i;
}

TEST(MotorTruth, AStepInsideTheSampleIsExactAgainstTheSplitDiscretisation) {
  // The analytic split: the reduced plant over [0, tau_s) with the quadratic restricted to it,
  // then over [tau_s, h) with the step added, each by its own exact discretisation.
  const ServoMotorParameters p;
  const double h = 1e-3;
  const double tau_s = 0.37e-3;
  const FullOrderMotor motor(p);
  const ThirdOrderPlant plant = reduced_plant(p);
  const DiscretePlant first = DiscretePlant::discretise(plant, tau_s);
  const DiscretePlant second = DiscretePlant::discretise(plant, h - tau_s);
  Eigen::Vector3d x_motor(0.02, 3.0, 0.4);  // moving, current flowing
  Eigen::Vector3d x_plant = motor.output_state(x_motor);
  for (int k = 0; k < 20; ++k) {
    SampleInput in = sinusoid_input(0.5, k * h, h);
    in.step_offset_s = tau_s;
    in.step_size = k % 2 == 0 ? 0.8 : -0.8;  // V at the amplifier
    x_motor = motor.advance(x_motor, in, h);
    const auto d = [&](double tau, double step) { return plant.b0 * (in.smooth_at(tau, h) + step); };
    x_plant = first.step(x_plant, in.u, d(0.0, 0.0), d(tau_s / 2.0, 0.0), d(tau_s, 0.0));
    x_plant = second.step(x_plant, in.u, d(tau_s, in.step_size), d((tau_s + h) / 2.0, in.step_size),
                          d(h, in.step_size));
    const Eigen::Vector3d y = motor.output_state(x_motor);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(y(i), x_plant(i), 1e-9 * std::max(1.0, std::abs(x_plant(i)))) << "k = " << k << " x" << i;
  }
  // The step matters at that scale: felt from tau = 0 it would move y'' by b0 S tau_s ~ 0.9 rad/s^2.
  EXPECT_GT(plant.b0 * 0.8 * tau_s, 1e3 * 1e-9 * std::abs(x_plant(2)));
}

TEST(MotorTruth, WithFrictionAgreesWithFineRk4AndReachesTheClosedFormSpeed) {
  // Two integrators of the same nonlinear ODE (error-controlled dopri5 against RK4 at 2000
  // sub-steps, whose own error is ~1e-12 here), then the steady speed of the friction test above.
  // 5e-9: the Coulomb term's tanh is steep while w crosses its smoothing speed (1e-3 rad/s) at the
  // start, where the global error reaches ~1.5 relative_tolerance.
  const ServoMotorParameters p;
  const FullOrderMotor motor(p, {.viscous_friction = 2.0, .coulomb_friction = 5.0});
  const double h = 1e-3;
  const double u = 2.0;
  Eigen::Vector3d x_truth = Eigen::Vector3d::Zero();
  Eigen::Vector3d x_rk4 = Eigen::Vector3d::Zero();
  for (int k = 0; k < 600; ++k) {
    x_truth = motor.advance(x_truth, SampleInput{.u = u}, h);
    if (k >= 100) continue;  // the transient is over; the steady state is checked in closed form
    x_rk4 = motor.step(x_rk4, u, h, 2000);
    for (int i = 0; i < 3; ++i)
      ASSERT_NEAR(x_truth(i), x_rk4(i), 5e-9 * std::max(1.0, std::abs(x_rk4(i)))) << "k = " << k << " x" << i;
  }
  const double r = p.r_p + p.k_a * p.k_i;
  const double w_steady = (p.k_a * p.k_pre * u - r * 5.0 / p.k_tp) / (p.k_a * p.k_pre * p.k_v + p.k_e + r * 2.0 / p.k_tp);
  EXPECT_NEAR(x_truth(1), w_steady, 1e-9 * w_steady);
}

TEST(MotorTruth, TheVoltageLimitsKinkCostsAccuracyOnlyWhereTheAmplifierLeavesIt) {
  // The clamp makes v(t) a kink where the amplifier leaves saturation (here in sample 8), which
  // the embedded error estimate under-reads: there the error jumps from ~1e-11 to ~4e-8 of the
  // state, and it decays after. RK4 at 4000 sub-steps is the reference.
  const ServoMotorParameters p;
  const FullOrderMotor motor(p, {.voltage_limit_v = 200.0, .viscous_friction = 2.0, .coulomb_friction = 5.0});
  const double h = 1e-3;
  Eigen::Vector3d x_truth = Eigen::Vector3d::Zero();
  Eigen::Vector3d x_rk4 = Eigen::Vector3d::Zero();
  double before_kink = 0.0;
  for (int k = 0; k < 40; ++k) {
    x_truth = motor.advance(x_truth, SampleInput{.u = 2.0}, h);
    x_rk4 = motor.step(x_rk4, 2.0, h, 4000);
    const double error = (x_truth - x_rk4).cwiseAbs().maxCoeff() / std::max(1.0, x_rk4.cwiseAbs().maxCoeff());
    ASSERT_LT(error, 1e-7) << "k = " << k;
    if (k < 7) before_kink = std::max(before_kink, error);
    EXPECT_LE(std::abs(motor.amplifier_voltage(x_truth, 2.0)), 200.0);
  }
  EXPECT_LT(before_kink, 1e-9);  // saturated and smooth: the usual accuracy
}

TEST(MotorTruth, AdvanceAllocatesNothingAndRefusesANonFiniteState) {
  const FullOrderMotor motor(ServoMotorParameters{}, {.voltage_limit_v = 100.0, .coulomb_friction = 1.0});
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  {
    test::AllocationCounter counter;
    for (int k = 0; k < 200; ++k) x = motor.advance(x, sinusoid_input(1.0, k * 1e-3, 1e-3), 1e-3);
    EXPECT_EQ(counter.allocations(), 0u);
  }
  EXPECT_TRUE(x.allFinite());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)motor.advance(Eigen::Vector3d(0.0, nan, 0.0), SampleInput{}, 1e-3, 2.5), SimulationDiverged);
  EXPECT_THAT(input_error_of([&] { (void)motor.advance(x, SampleInput{}, 0.0); }), HasSubstr("sample_time_s"));
}

TEST(ServoMotor, ValidationNamesTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(input_error_of([&] { validate(ServoMotorParameters{.l_p = -1.0}); }), HasSubstr("motor.l_p"));
  EXPECT_THAT(input_error_of([&] { validate(ServoMotorParameters{.gear_ratio = 0.0}); }),
              HasSubstr("motor.gear_ratio"));
  EXPECT_THAT(input_error_of([&] { validate(ServoMotorParameters{.k_e = nan}, "legs[1].motor"); }),
              HasSubstr("legs[1].motor.k_e"));
  EXPECT_THAT(input_error_of([&] { (void)reduced_plant(ServoMotorParameters{.j_load = -0.1}); }),
              HasSubstr("motor.j_load"));
  EXPECT_THAT(input_error_of([&] { validate(MotorExtras{.voltage_limit_v = 0.0}); }),
              HasSubstr("motor_extras.voltage_limit_v"));
  EXPECT_THAT(input_error_of([&] { FullOrderMotor m({}, {.coulomb_smoothing = 0.0}); }),
              HasSubstr("motor_extras.coulomb_smoothing"));
  EXPECT_THAT(input_error_of([&] { FullOrderMotor m(ServoMotorParameters{.r_p = nan}); }),
              HasSubstr("motor.r_p"));
  const FullOrderMotor motor(ServoMotorParameters{});
  EXPECT_THAT(input_error_of([&] { (void)motor.simulate({1.0}, 1e-3, 0); }), HasSubstr("substeps"));
  EXPECT_THAT(input_error_of([&] { (void)motor.simulate({1.0}, -1e-3); }), HasSubstr("sample_time_s"));
  EXPECT_THAT(input_error_of([&] { (void)motor.simulate({1.0, nan}, 1e-3); }), HasSubstr("u[1]"));
  EXPECT_NO_THROW(validate(ServoMotorParameters{}));
  EXPECT_NO_THROW(validate(MotorExtras{}));
}

}  // namespace
}  // namespace fsmc
