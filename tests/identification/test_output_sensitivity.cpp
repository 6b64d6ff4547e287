// The simulated output and its derivatives: the output against core's own exact discretisation,
// the derivatives against finite differences (Richardson-extrapolated, so the comparison is tight)
// and against what linearity makes exact (y is linear in b0 and in the initial state).
#include "fsmc/identification/output_sensitivity.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <functional>

#include "fsmc/identification/excitation.hpp"
#include "identification_fixture.hpp"
#include "support/input_error.hpp"

namespace fsmc::identification {
namespace {

using ::testing::HasSubstr;
using test::input_error_of;

std::vector<double> prbs(std::size_t n, double h) {
  return make_input({.kind = InputKind::prbs, .clock_period_s = 5 * h, .seed = 3}, n, h);
}

TEST(OutputSensitivity, OutputEqualsCoresExactDiscretisation) {
  for (const auto& [plant, h] : {std::pair{test::paper_plant(), 1e-3}, std::pair{test::moderate_plant, 0.05}}) {
    const std::vector<double> u = prbs(400, h);
    const std::vector<double> y = simulate_output(plant, h, u);
    const DiscretePlant d = DiscretePlant::discretise(plant, h);
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    const double scale = test::peak(y);
    for (std::size_t k = 0; k < u.size(); ++k) {
      ASSERT_NEAR(y[k], x(0), 1e-12 * scale) << "sample " << k;
      x = d.step(x, u[k], 0.0, 0.0, 0.0);
    }
  }
}

TEST(OutputSensitivity, StepResponseMatchesCore) {
  const ThirdOrderPlant p = test::paper_plant();
  const std::vector<double> y = simulate_output(p, 1e-3, std::vector<double>(500, 2.0));
  const std::vector<double> expected = step_response(p, 1e-3, 499, 2.0);
  for (std::size_t k = 0; k < y.size(); ++k) EXPECT_NEAR(y[k], expected[k], 1e-13 * test::peak(expected));
}

//! y(theta) with one SI quantity of (a0, a1, a2, b0, y0, y0', y0'') moved by `delta`.
std::vector<double> perturbed(ThirdOrderPlant p, Eigen::Vector3d x0, std::size_t column, double delta, double h,
                              const std::vector<double>& u) {
  switch (column) {
    case col_a0: p.a0 += delta; break;
    case col_a1: p.a1 += delta; break;
    case col_a2: p.a2 += delta; break;
    case col_b0: p.b0 += delta; break;
    default: x0(static_cast<Eigen::Index>(column - col_y0)) += delta; break;
  }
  return simulate_output(p, h, u, x0);
}

TEST(OutputSensitivity, JacobianMatchesRichardsonExtrapolatedDifferences) {
  struct Case {
    ThirdOrderPlant plant;
    Eigen::Vector3d x0;
    double h;
  };
  const ThirdOrderPlant paper_with_a0{.a0 = 2e5, .a1 = test::paper_plant().a1, .a2 = test::paper_plant().a2,
                                      .b0 = test::paper_plant().b0};
  for (const Case& c : {Case{test::moderate_plant, Eigen::Vector3d(0.3, -0.2, 0.5), 0.05},
                        Case{paper_with_a0, Eigen::Vector3d(1e-3, 0.05, -3.0), 1e-3}}) {
    const std::size_t n = 300;
    const std::vector<double> u = prbs(n, c.h);
    std::vector<double> y(n), jacobian(sensitivity_columns * n);
    simulate_output(SensitivityDiscretisation::discretise(c.plant, c.h), u, c.x0, 0, y, jacobian);
    const std::array<double, 7> theta = {c.plant.a0, c.plant.a1, c.plant.a2, c.plant.b0, c.x0(0), c.x0(1), c.x0(2)};
    for (std::size_t column = 0; column < sensitivity_columns; ++column) {
      // Central differences at steps d and d/2, extrapolated: error O(d^4) instead of O(d^2).
      const double d = 1e-3 * std::max(std::abs(theta[column]), column >= col_y0 ? 1e-2 : 1.0);
      auto central = [&](double step, std::size_t k, const std::vector<double>& plus, const std::vector<double>& minus) {
        return (plus[k] - minus[k]) / (2.0 * step);
      };
      const auto p1 = perturbed(c.plant, c.x0, column, d, c.h, u), m1 = perturbed(c.plant, c.x0, column, -d, c.h, u);
      const auto p2 = perturbed(c.plant, c.x0, column, d / 2, c.h, u),
                 m2 = perturbed(c.plant, c.x0, column, -d / 2, c.h, u);
      double largest = 0.0;
      for (std::size_t k = 0; k < n; ++k) largest = std::max(largest, std::abs(jacobian[sensitivity_columns * k + column]));
      ASSERT_GT(largest, 0.0) << "column " << column;
      for (std::size_t k = 0; k < n; ++k) {
        const double richardson = (4.0 * central(d / 2, k, p2, m2) - central(d, k, p1, m1)) / 3.0;
        EXPECT_NEAR(jacobian[sensitivity_columns * k + column], richardson, 1e-7 * largest)
            << "column " << column << ", sample " << k;
      }
    }
  }
}

TEST(OutputSensitivity, LinearityInB0AndInTheInitialStateIsExact) {
  const ThirdOrderPlant p = test::paper_plant();
  const double h = 1e-3;
  const std::size_t n = 500;
  const std::vector<double> u = prbs(n, h);
  const Eigen::Vector3d x0(2e-3, 0.1, -5.0);
  std::vector<double> y(n), j(sensitivity_columns * n);
  simulate_output(SensitivityDiscretisation::discretise(p, h), u, x0, 0, y, j);
  const std::vector<double> forced = simulate_output(p, h, u);  // from rest
  const double scale = test::peak(y);
  for (std::size_t k = 0; k < n; ++k) {
    const double* row = j.data() + sensitivity_columns * k;
    // y = b0 dy/db0 + (dy/dx0) x0, and the forced part alone is b0 dy/db0.
    EXPECT_NEAR(p.b0 * row[col_b0], forced[k], 1e-12 * scale);
    EXPECT_NEAR(row[col_y0] * x0(0) + row[col_dy0] * x0(1) + row[col_ddy0] * x0(2), y[k] - forced[k], 1e-12 * scale);
  }
  EXPECT_EQ(j[col_y0], 1.0);  // y_0 = x0(0)
  EXPECT_EQ(y[0], x0(0));
}

TEST(OutputSensitivity, DelayShiftsTheInputWithRestBeforeTheRecord) {
  const ThirdOrderPlant p = test::paper_plant();
  const std::vector<double> u = prbs(300, 1e-3);
  std::vector<double> shifted(3, 0.0);
  shifted.insert(shifted.end(), u.begin(), u.end() - 3);
  const auto model = SensitivityDiscretisation::discretise(p, 1e-3);
  std::vector<double> delayed(300), reference(300);
  simulate_output(model, u, Eigen::Vector3d::Zero(), 3, delayed);
  simulate_output(model, shifted, Eigen::Vector3d::Zero(), 0, reference);
  EXPECT_EQ(delayed, reference);
}

TEST(OutputSensitivity, SelectedColumnsAreThoseOfTheFullJacobian) {
  const ThirdOrderPlant p = test::moderate_plant;
  const std::vector<double> u = prbs(200, 0.05);
  const auto model = SensitivityDiscretisation::discretise(p, 0.05);
  const Eigen::Vector3d x0(0.1, 0.2, 0.3);
  std::vector<double> y(200), full(7 * 200), some(3 * 200);
  simulate_output(model, u, x0, 1, y, full);
  const std::array<std::size_t, 3> columns = {col_ddy0, col_a1, col_b0};
  simulate_output(model, u, x0, 1, y, some, columns);
  for (std::size_t k = 0; k < 200; ++k)
    for (std::size_t i = 0; i < columns.size(); ++i) EXPECT_EQ(some[3 * k + i], full[7 * k + columns[i]]);
}

TEST(OutputSensitivity, RefusesBadSizesColumnsAndOverflow) {
  const auto model = SensitivityDiscretisation::discretise(test::moderate_plant, 0.05);
  std::vector<double> y(10), u(5), j(7 * 10);
  EXPECT_THAT(test::logic_error_of([&] { simulate_output(model, u, Eigen::Vector3d::Zero(), 0, y); }),
              HasSubstr("10 outputs need at least 9 inputs, got 5"));
  u.resize(9);
  std::vector<double> short_jacobian(5);
  EXPECT_THAT(test::logic_error_of([&] { simulate_output(model, u, Eigen::Vector3d::Zero(), 0, y, short_jacobian); }),
              HasSubstr("the jacobian needs 70 values"));
  const std::array<std::size_t, 2> repeated = {col_a1, col_a1};
  std::vector<double> two(20);
  EXPECT_THAT(test::logic_error_of([&] { simulate_output(model, u, Eigen::Vector3d::Zero(), 0, y, two, repeated); }),
              HasSubstr("unknown or repeated"));
  EXPECT_THAT(input_error_of([] { (void)SensitivityDiscretisation::discretise(test::moderate_plant, 0.0); }),
              HasSubstr("sample_time_s"));
  EXPECT_THAT(input_error_of([] { (void)SensitivityDiscretisation::discretise({.a2 = -1e3, .b0 = 1.0}, 10.0); }),
              HasSubstr("overflows"));
  EXPECT_THAT(input_error_of([] { (void)SensitivityDiscretisation::discretise({.b0 = 0.0}, 1e-3); }),
              HasSubstr("plant.b0"));
}

}  // namespace
}  // namespace fsmc::identification
