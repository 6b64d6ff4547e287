// The engine of the fit on records as they come: uniform records as the one-sample-time
// discretisation, irregular times and fractional delays against a fine uniform grid on which
// they are whole samples, speed as the analytic derivative, the dead zone by hand, and every
// derivative against Richardson-extrapolated differences.
#include "fsmc/identification/record_simulator.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fsmc/identification/excitation.hpp"
#include "identification_fixture.hpp"
#include "support/input_error.hpp"

namespace fsmc::identification {
namespace {

using ::testing::HasSubstr;
using test::input_error_of;

std::vector<double> uniform_times(std::size_t n, double h, double t0 = 0.0) {
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = t0 + static_cast<double>(k) * h;
  return t;
}

TEST(RecordSimulator, UniformRecordIsTheOneSampleTimeDiscretisation) {
  const ThirdOrderPlant plant = test::paper_plant();
  const std::vector<double> u = make_input({.kind = InputKind::prbs, .clock_period_s = 5e-3}, 500, 1e-3);
  const std::vector<double> t = uniform_times(500, 1e-3, 3.0);
  const std::vector<double> y = simulate_servo(servo_model_of(plant), t, u);
  const std::vector<double> expected = simulate_output(plant, 1e-3, u);
  for (std::size_t k = 0; k < y.size(); ++k) ASSERT_NEAR(y[k], expected[k], 1e-12 * test::peak(expected)) << k;
  EXPECT_EQ(RecordSimulator(t, 0.0, ModelOrder::third, OutputKind::angle).distinct_lengths(), 1u);
}

TEST(RecordSimulator, EventDrivenTimesAndAFractionalDelayMatchAFineUniformGrid) {
  // Events at random multiples of a fine step d; on the grid of d the record is uniform, the
  // input held between events, and a delay of 37 d is whole: the legacy simulation is the truth.
  const ThirdOrderPlant plant = test::paper_plant();
  const double d = 1e-4;
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> gap(3, 25), level(-2, 2);
  std::vector<std::size_t> events = {0};
  while (events.back() < 6000) events.push_back(events.back() + static_cast<std::size_t>(gap(rng)));
  std::vector<double> t, u;
  for (const std::size_t e : events) {
    t.push_back(static_cast<double>(e) * d);
    u.push_back(0.5 * level(rng));
  }
  std::vector<double> fine_u(events.back() + 1);
  for (std::size_t i = 0; i + 1 < events.size(); ++i)
    for (std::size_t k = events[i]; k < events[i + 1]; ++k) fine_u[k] = u[i];
  for (const std::size_t delay : {std::size_t{0}, std::size_t{37}}) {
    const std::vector<double> fine = simulate_output(plant, d, fine_u, Eigen::Vector3d::Zero(), delay);
    ServoModel model = servo_model_of(plant);
    model.delay_s = static_cast<double>(delay) * d;
    const std::vector<double> y = simulate_servo(model, t, u);
    for (std::size_t i = 0; i < events.size(); ++i)
      ASSERT_NEAR(y[i], fine[events[i]], 1e-9 * test::peak(fine)) << "event " << i << ", delay " << delay;
  }
  const RecordSimulator irregular(t, 0.0, ModelOrder::third, OutputKind::angle);
  EXPECT_GT(irregular.distinct_lengths(), 10u);
  EXPECT_LE(irregular.distinct_lengths(), 23u);  // the gaps 3..25 fine steps
  // A fractional delay on a uniform record: two segment lengths.
  EXPECT_EQ(RecordSimulator(uniform_times(50, 1e-3), 2.5e-3, ModelOrder::third, OutputKind::angle).distinct_lengths(), 2u);
}

TEST(RecordSimulator, FirstOrderStepAndItsSpeedAreTheAnalyticResponses) {
  // K/(s(tau s + 1)) = b0/(s^2 + a1 s), a1 = 1/tau, b0 = K/tau; a step U from rest at t_0:
  //   speed K U (1 - e^(-t/tau)),  angle K U (t - tau (1 - e^(-t/tau))).
  const double k_gain = 2.0, tau = 0.05, level = 12.0;
  const ServoModel model{.order = ModelOrder::first, .a1 = 1.0 / tau, .b0 = k_gain / tau};
  const std::vector<double> t = uniform_times(400, 1e-3);
  const std::vector<double> u(t.size(), level);
  const std::vector<double> angle = simulate_servo(model, t, u, OutputKind::angle);
  const std::vector<double> speed = simulate_servo(model, t, u, OutputKind::speed);
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double decay = 1.0 - std::exp(-t[k] / tau);
    EXPECT_NEAR(speed[k], k_gain * level * decay, 1e-12 * k_gain * level) << k;
    EXPECT_NEAR(angle[k], k_gain * level * (t[k] - tau * decay), 1e-12 * k_gain * level * t.back()) << k;
  }
}

TEST(RecordSimulator, DeadZoneAndOffsetShapeTheInputAsWrittenByHand) {
  const ServoModel model{.order = ModelOrder::first, .a1 = 20.0, .b0 = 40.0, .input_offset_v = 0.1, .dead_zone_v = 0.3};
  EXPECT_EQ(model.effective_input(0.35), 0.0);         // |0.25| inside the zone
  EXPECT_NEAR(model.effective_input(1.1), 0.7, 1e-15);  // 1.0 - 0.3
  EXPECT_NEAR(model.effective_input(-1.0), -0.8, 1e-15);
  // The model with the zone is the linear model driven by the shaped input.
  const std::vector<double> t = uniform_times(300, 2e-3);
  std::vector<double> u(t.size()), v(t.size());
  for (std::size_t k = 0; k < u.size(); ++k) {
    u[k] = 1.5 * std::sin(0.05 * static_cast<double>(k));
    v[k] = model.effective_input(u[k]);
  }
  const ServoModel linear{.order = ModelOrder::first, .a1 = 20.0, .b0 = 40.0};
  const std::vector<double> y = simulate_servo(model, t, u), expected = simulate_servo(linear, t, v);
  for (std::size_t k = 0; k < y.size(); ++k) EXPECT_NEAR(y[k], expected[k], 1e-12) << k;
}

struct JacobianCase {
  const char* name;
  ServoModel model;
  OutputKind output;
  Eigen::Vector3d x0;
  bool irregular;
};

void PrintTo(const JacobianCase& c, std::ostream* os) { *os << c.name; }

class RecordSimulatorJacobian : public ::testing::TestWithParam<JacobianCase> {};

TEST_P(RecordSimulatorJacobian, MatchesRichardsonExtrapolatedDifferences) {
  const JacobianCase& c = GetParam();
  const std::size_t n = 300;
  const double h = 1e-3;
  std::vector<double> t = uniform_times(n, h);
  if (c.irregular)
    for (std::size_t k = 1; k < n; ++k) t[k] = t[k - 1] + h * (0.6 + 0.8 * std::fmod(0.618 * static_cast<double>(k), 1.0));
  std::vector<double> u(n);
  for (std::size_t k = 0; k < n; ++k) u[k] = ((k / 9) % 3 == 0 ? 1.2 : -0.7) + 0.4 * std::sin(0.11 * static_cast<double>(k));
  const bool third = c.model.order == ModelOrder::third;
  std::vector<std::size_t> columns = {col_a0, col_a1, col_b0, col_offset, col_dead_zone, col_y0, col_dy0};
  if (third) columns.insert(columns.end(), {col_a2, col_ddy0});
  RecordSimulator sim(t, c.model.delay_s, c.model.order, c.output);
  ASSERT_TRUE(sim.set_model(c.model, true));
  std::vector<double> y(n), jacobian(n * columns.size());
  sim.simulate(u, c.x0, y, jacobian, columns);

  auto output = [&](std::size_t column, double delta) {
    ServoModel m = c.model;
    Eigen::Vector3d x0 = c.x0;
    switch (column) {
      case col_a0: m.a0 += delta; break;
      case col_a1: m.a1 += delta; break;
      case col_a2: m.a2 += delta; break;
      case col_b0: m.b0 += delta; break;
      case col_offset: m.input_offset_v += delta; break;
      case col_dead_zone: m.dead_zone_v += delta; break;
      default: x0(static_cast<Eigen::Index>(column - col_y0)) += delta; break;
    }
    return simulate_servo(m, t, u, c.output, x0);
  };
  const double a[3] = {c.model.a0, c.model.a1, c.model.a2};
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const std::size_t col = columns[i];
    double size = 1e-2;
    if (col <= col_a2) size = std::max(std::abs(a[col]), 1.0);
    if (col == col_b0) size = std::abs(c.model.b0);
    // The dead zone and the offset move v's kinks: a small step keeps them off the samples' levels.
    const double d = (col == col_offset || col == col_dead_zone ? 1e-5 : 1e-4) * size;
    const auto p1 = output(col, d), m1 = output(col, -d), p2 = output(col, d / 2), m2 = output(col, -d / 2);
    double peak = 0.0, worst = 0.0, y_peak = 0.0;
    for (std::size_t k = 0; k < n; ++k) y_peak = std::max(y_peak, std::abs(y[k]));
    for (std::size_t k = 0; k < n; ++k) {
      const double richardson = (4.0 * (p2[k] - m2[k]) / d - (p1[k] - m1[k]) / (2.0 * d)) / 3.0;
      peak = std::max(peak, std::abs(richardson));
      worst = std::max(worst, std::abs(jacobian[k * columns.size() + i] - richardson));
    }
    // Beyond 1e-6 relative, the differences' own rounding floor: ~1e3 eps |y| / d.
    EXPECT_LE(worst, 1e-6 * peak + 1e3 * 2.2e-16 * y_peak / d) << "column " << col << ": peak " << peak;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Models, RecordSimulatorJacobian,
    ::testing::Values(
        JacobianCase{"third_angle", {.order = ModelOrder::third, .a0 = 2e4, .a1 = 1.2e5, .a2 = 480, .b0 = 3000,
                                     .input_offset_v = 0.05, .dead_zone_v = 0.2},
                     OutputKind::angle, Eigen::Vector3d(0.01, 0.3, -5.0), false},
        JacobianCase{"third_speed_irregular_delay",
                     {.order = ModelOrder::third, .a0 = 0.0, .a1 = 1.2e5, .a2 = 480, .b0 = 3000, .delay_s = 2.3e-3,
                      .input_offset_v = -0.05, .dead_zone_v = 0.1},
                     OutputKind::speed, Eigen::Vector3d(0.0, 0.3, -5.0), true},
        JacobianCase{"first_speed", {.order = ModelOrder::first, .a1 = 30.0, .b0 = 60.0, .dead_zone_v = 0.15},
                     OutputKind::speed, Eigen::Vector3d(0.0, 0.5, 0.0), false},
        JacobianCase{"second_angle_irregular",
                     {.order = ModelOrder::second, .a0 = 900.0, .a1 = 12.0, .b0 = 500.0, .delay_s = 0.7e-3,
                      .input_offset_v = 0.2},
                     OutputKind::angle, Eigen::Vector3d(0.02, -0.4, 0.0), true}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(RecordSimulator, RefusesBadTimesDelaysAndColumns) {
  EXPECT_THAT(input_error_of([] { RecordSimulator({std::vector<double>{0.0}}, 0.0, ModelOrder::third, OutputKind::angle); }),
              HasSubstr("at least two"));
  EXPECT_THAT(input_error_of([] {
                RecordSimulator(std::vector<double>{0.0, 1.0, 1.0}, 0.0, ModelOrder::third, OutputKind::angle);
              }),
              HasSubstr("t[2] does not increase"));
  EXPECT_THAT(input_error_of([] { RecordSimulator(uniform_times(5, 1.0), -1.0, ModelOrder::third, OutputKind::angle); }),
              HasSubstr("delay"));
  RecordSimulator sim(uniform_times(5, 1.0), 0.0, ModelOrder::first, OutputKind::angle);
  ASSERT_TRUE(sim.set_model({.order = ModelOrder::first, .a1 = 1.0, .b0 = 1.0}, true));
  std::vector<double> y(5), jacobian(5);
  const std::vector<double> u(5, 1.0);
  const std::array<std::size_t, 1> a2 = {col_a2};
  EXPECT_THAT(test::logic_error_of([&] { sim.simulate(u, Eigen::Vector3d::Zero(), y, jacobian, a2); }),
              HasSubstr("not in the model"));
  EXPECT_FALSE(sim.set_model({.order = ModelOrder::third, .a1 = 1.0, .a2 = 1.0, .b0 = 1.0}, false));
}

}  // namespace
}  // namespace fsmc::identification
