#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "fsmc/core/metrics.hpp"

namespace fsmc {
namespace {

TEST(ErrorMetrics, TrapezoidalIntegralsOfALinearErrorAreExact) {
  // e(t) = t on [0, T]: iae = T^2/2 exactly; ise = T^3/3 + T h^2/6 and itae = T^3/3 + T h^2/6 by
  // the trapezoidal rule (its known error for t^2 is h^2 T / 6).
  const double h = 0.01;
  const int n = 500;
  const double duration = n * h;
  std::vector<double> e(n + 1);
  for (int k = 0; k <= n; ++k) e[k] = k * h;
  const ErrorMetrics m = error_metrics(e, h);
  EXPECT_NEAR(m.iae, duration * duration / 2, 1e-12);
  EXPECT_NEAR(m.ise, duration * duration * duration / 3 + duration * h * h / 6, 1e-10);
  EXPECT_NEAR(m.itae, duration * duration * duration / 3 + duration * h * h / 6, 1e-10);
  EXPECT_NEAR(m.rms, std::sqrt(m.ise / duration), 1e-15);
  EXPECT_DOUBLE_EQ(m.max_abs_error, duration);
}

TEST(ErrorMetrics, UseTheMagnitudeOfTheError) {
  const std::vector<double> e{0.0, -2.0, 1.0, -3.0};
  const ErrorMetrics m = error_metrics(e, 1.0);
  EXPECT_DOUBLE_EQ(m.iae, 0.5 * (0 + 2) + 0.5 * (2 + 1) + 0.5 * (1 + 3));
  EXPECT_DOUBLE_EQ(m.max_abs_error, 3.0);
}

LegTrace trace_with_u(std::vector<double> u) {
  LegTrace t;
  t.error.assign(u.size(), 0.0);
  t.u = std::move(u);
  return t;
}

TEST(LegMetrics, ChatteringIsTheTotalVariationOfTheAppliedCommandPerSecond) {
  // Samples 0..n-1 are applied; an alternating +-1 V command varies by 2 V every sample.
  const double h = 1e-3;
  std::vector<double> u(1001);
  for (std::size_t k = 0; k < u.size(); ++k) u[k] = (k % 2 == 0) ? 1.0 : -1.0;
  const LegMetrics m = leg_metrics(trace_with_u(u), h, std::numeric_limits<double>::infinity());
  EXPECT_NEAR(m.chattering, 2.0 * 999 / (1000 * h), 1e-9);
  EXPECT_NEAR(m.energy, 1000 * h, 1e-12);
  EXPECT_DOUBLE_EQ(m.peak_u, 1.0);
  EXPECT_DOUBLE_EQ(m.saturated_fraction, 0.0);
}

TEST(LegMetrics, ConstantCommandHasNoChatteringAndEnergyUSquaredT) {
  const LegMetrics m = leg_metrics(trace_with_u(std::vector<double>(101, -3.0)), 0.01, 3.0);
  EXPECT_DOUBLE_EQ(m.chattering, 0.0);
  EXPECT_NEAR(m.energy, 9.0 * 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.peak_u, 3.0);
  EXPECT_DOUBLE_EQ(m.saturated_fraction, 1.0);  // every applied sample sits at the 3 V limit
}

TEST(Metrics, TaskSpaceErrorIsTheDistanceInMillimetres) {
  Trace trace;
  trace.sample_time_s = 0.5;
  ReferenceTable references{.sample_time_s = 0.5, .time_s = {0.0, 0.5, 1.0}};
  references.task_position_m = {Vec2(0.25, 0.25), Vec2(0.25, 0.25), Vec2(0.25, 0.25)};
  trace.references = std::make_shared<const ReferenceTable>(std::move(references));
  trace.legs.assign(3, trace_with_u({0.0, 0.0, 0.0}));
  trace.task_actual_m = {Vec2(0.25, 0.25), Vec2(0.253, 0.254), Vec2(0.25, 0.25)};
  const Metrics m = compute_metrics(trace, 10.0);
  EXPECT_NEAR(m.task_mm->max_abs_error, 5.0, 1e-9);
  EXPECT_NEAR(m.task_mm->iae, 0.5 * 0.5 * 5.0 * 2, 1e-9);
  EXPECT_EQ(m.legs.size(), 3u);  // one per leg of the trace
}

}  // namespace
}  // namespace fsmc
