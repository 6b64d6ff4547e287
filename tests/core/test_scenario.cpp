#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/enum_table_checks.hpp"
#include "fsmc/core/errors.hpp"
#include "fsmc/core/scenario.hpp"
#include "support/input_error.hpp"

namespace fsmc {
namespace {

using ::testing::AllOf;
using ::testing::EndsWith;
using ::testing::StartsWith;

TEST(ControllerKind, NamesRoundTrip) {
  test::check_enum_table<ControllerKind>();
  // Hand-written: the message a user sees, case kept as typed. The paper's and the first laws
  // come first in the registry's order; a law registered later joins the end of the list.
  const std::string last(to_string(all_controller_kinds.back()));
  EXPECT_THAT(test::input_error_of([] { (void)parse_enum<ControllerKind>("Classic", "--controller"); }),
              AllOf(StartsWith("--controller: expected classic, boundary, fuzzy, super_twisting"),
                    EndsWith(" or " + last + ", got 'Classic'")));
  EXPECT_THAT(test::input_error_of([] { (void)parse_enum<ControllerKind>("", "controller"); }),
              AllOf(StartsWith("controller: expected classic, boundary, fuzzy, super_twisting"), EndsWith(", got ''")));
  EXPECT_THAT(enum_word_list<ControllerKind>(), StartsWith("classic | boundary | fuzzy | super_twisting | pid"));
}

TEST(Scenario, PaperCaseUsesThePaperMotorAndTheDisturbanceBound) {
  const Scenario s = Scenario::paper();
  EXPECT_NEAR(s.plant.b0, 3007.48, 0.01);
  EXPECT_DOUBLE_EQ(s.gains.classic.disturbance_bound, s.disturbance.bound());
  EXPECT_DOUBLE_EQ(s.task_motion().duration_s, 10.0);
  EXPECT_DOUBLE_EQ(s.simulation.sample_time_s, 1e-3);
}

class PaperScenario : public ::testing::TestWithParam<ControllerKind> {};

TEST_P(PaperScenario, EveryControllerTracksTheMotionStably) {
  const RunResult r = run(Scenario::paper(), GetParam());
  const Scenario s = Scenario::paper();
  const std::size_t n = static_cast<std::size_t>(std::llround(total_time_s(s.motion) / s.simulation.sample_time_s)) + 1;
  ASSERT_EQ(r.trace.size(), n);
  for (const LegMetrics& leg : r.metrics.legs) {
    // The whole motion sweeps ~0.2 rad per leg; hand-picked gains must track it to a small fraction.
    EXPECT_LT(leg.error.max_abs_error, 1e-3);
    EXPECT_LT(leg.peak_u, s.simulation.u_max_v);
  }
  EXPECT_LT(r.metrics.task_mm->max_abs_error, 1.0);
  // The recovered end point ends where the motion ends, and its speed follows the desired one.
  EXPECT_LT((r.trace.task_actual_m.back() - s.task_motion().end_m).norm(), 1e-3);
  const std::vector<Vec2> actual_velocity = r.trace.task_actual_velocity_m_s();
  ASSERT_EQ(actual_velocity.size(), n);
  double peak_speed = 0.0, worst_speed_error = 0.0;
  for (std::size_t k = 0; k < r.trace.size(); ++k) {
    peak_speed = std::max(peak_speed, r.trace.task_desired_velocity_m_s()[k].norm());
    worst_speed_error = std::max(worst_speed_error, (actual_velocity[k] - r.trace.task_desired_velocity_m_s()[k]).norm());
  }
  EXPECT_NEAR(peak_speed, 1.875 * std::sqrt(2.0) * 0.05 / 10.0, 1e-9);  // minimum jerk: 15/8 of the mean
  EXPECT_LT(worst_speed_error, 0.5 * peak_speed);
  // C' is the derivative of C: central differences of the stored end points, an independent route
  // (positions only, no Jacobian), agree to the trapezoid's error over 2 ms.
  double worst_derivative_error = 0.0;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const Vec2 difference = (r.trace.task_actual_m[k + 1] - r.trace.task_actual_m[k - 1]) / (2.0 * s.simulation.sample_time_s);
    worst_derivative_error = std::max(worst_derivative_error, (difference - actual_velocity[k]).norm());
  }
  EXPECT_LT(worst_derivative_error, 0.05 * peak_speed);
}

INSTANTIATE_TEST_SUITE_P(AllControllers, PaperScenario, ::testing::ValuesIn(all_controller_kinds),
                         [](const auto& p) { return std::string(to_string(p.param)); });

TEST(Run, LegsThatNoLongerMeetAtAnEndPointEndTheRunAsDivergedNotAsBadInput) {
  // The paper's hand-picked fuzzy gains with a model 20 % off (a_i x 1.2, b0 x 0.8): the legs run
  // away until forward kinematics finds no end point, long before |e| reaches the 10 rad limit.
  Scenario s = Scenario::paper();
  s.controller_model = ThirdOrderPlant{.a0 = s.plant.a0 * 1.2, .a1 = s.plant.a1 * 1.2, .a2 = s.plant.a2 * 1.2,
                                       .b0 = s.plant.b0 * 0.8};
  try {
    (void)run(s, ControllerKind::fuzzy);
    FAIL() << "expected SimulationDiverged";
  } catch (const SimulationDiverged& e) {
    EXPECT_EQ(e.leg(), 0);
    EXPECT_GT(e.time_s(), 0.0);
    EXPECT_THAT(e.what(), ::testing::HasSubstr("no common end point"));
  }
}

TEST(Scenario, FuzzyAndBoundaryLayerChatterFarLessThanClassicOnThePaperCase) {
  const Scenario s = Scenario::paper();
  const double classic = run(s, ControllerKind::classic).metrics.legs[0].chattering;
  EXPECT_LT(run(s, ControllerKind::fuzzy).metrics.legs[0].chattering, 0.1 * classic);
  EXPECT_LT(run(s, ControllerKind::boundary).metrics.legs[0].chattering, 0.1 * classic);
}

TEST(Scenario, ControllerModelIsSeparateFromThePlant) {
  Scenario s = Scenario::paper();
  EXPECT_DOUBLE_EQ(s.model().b0, s.plant.b0);
  s.controller_model = s.plant;
  s.controller_model->b0 *= 1.2;
  EXPECT_DOUBLE_EQ(s.model().b0, 1.2 * s.plant.b0);
  EXPECT_NE(run(s, ControllerKind::classic).metrics.legs[0].error.iae,
            run(Scenario::paper(), ControllerKind::classic).metrics.legs[0].error.iae);
}

TEST(Scenario, ValidationNamesTheOffendingField) {
  Scenario s = Scenario::paper();
  s.gains.fuzzy.surface.c0 = -1.0;
  try {
    validate(s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("controllers.fuzzy.surface.c0"));
  }
}

}  // namespace
}  // namespace fsmc
