// The mechanism kinds (mechanism_registry.hpp) and the joint-space motion (motion.hpp):
// - one independent axis run through the scenario (run) is the paper's leg run alone
//   (simulate_leg, the leg loop without a mechanism) on the same references, to the bit;
// - N axes are N such legs, each on its own motion;
// - a joint move's references are the time scaling's closed forms (hand-derived values below);
// - what a kind refuses (a task-space motion for axes, a coupled truth, a count of 0) is one line
//   naming the key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "fsmc/core/mechanisms/axes.hpp"
#include "fsmc/core/mechanisms/planar_3rrr.hpp"
#include "fsmc/core/reduced_truth.hpp"
#include "fsmc/core/reference_checks.hpp"
#include "fsmc/core/scenario.hpp"
#include "support/allocation_counter.hpp"
#include "support/input_error.hpp"

namespace fsmc {
namespace {

using ::testing::HasSubstr;
using test::input_error_of;

//! The paper's servo, disturbance and gains on `count` independent axes, each moving by its own
//! amount in joint space.
Scenario axes_scenario(std::size_t count) {
  Scenario s = Scenario::paper();
  s.name = "axes";
  s.mechanism = AxesSpec{.count = count};
  JointMotion move{.duration_s = 1.0, .rest_before_s = 0.1, .rest_after_s = 0.2};
  move.start.assign(count, 0.0);
  move.end.clear();
  for (std::size_t i = 0; i < count; ++i) move.end.push_back(0.02 * static_cast<double>(i + 1));
  s.motion = move;
  s.truth.kind = TruthKind::reduced;
  s.truth.extras.assign(count, MotorExtras{});
  return s;
}

TEST(MechanismKinds, EveryKindHasItsWordAndItsDefaults) {
  EXPECT_EQ(enum_word_list<MechanismKind>(), "planar_3rrr | axes");
  for (const MechanismKind kind : all_mechanism_kinds) {
    const MechanismSpec spec = default_spec(kind);
    EXPECT_EQ(kind_of(spec), kind);
    EXPECT_EQ(make_mechanism(spec)->kind(), kind);
    EXPECT_EQ(make_mechanism(spec)->axes(), axes_of(spec));
  }
  EXPECT_EQ(kind_of(Scenario::paper().mechanism), MechanismKind::planar_3rrr);  // the paper's robot by default
  EXPECT_EQ(Scenario::paper().axes(), 3u);
}

// Each axis of an `axes` scenario is the paper's leg alone: simulate_leg on the axis's
// references, with the scenario's plant, disturbance and law, gives the same samples bit for bit.
TEST(MechanismKinds, AnIndependentAxisIsTheReducedLegRunAlone) {
  for (const std::size_t count : {std::size_t{1}, std::size_t{3}}) {
    const Scenario s = axes_scenario(count);
    ASSERT_NO_THROW(validate(s));
    const RunResult r = run(s, ControllerKind::fuzzy);
    ASSERT_EQ(r.trace.legs.size(), count);
    EXPECT_TRUE(r.trace.task_actual_m.empty());
    EXPECT_FALSE(r.metrics.task_mm.has_value());
    const ReferenceTable references = sample_joint_motion(std::get<JointMotion>(s.motion), s.simulation.sample_time_s);
    for (std::size_t axis = 0; axis < count; ++axis) {
      LegTrace alone;
      const auto law = make_controller(ControllerKind::fuzzy, s);
      simulate_leg(DiscretePlant::discretise(s.plant, s.simulation.sample_time_s), s.disturbance, *law,
                   references.legs[axis], s.simulation, static_cast<int>(axis) + 1, alone);
      EXPECT_EQ(r.trace.legs[axis].position, alone.position) << count << " axes, axis " << axis + 1;
      EXPECT_EQ(r.trace.legs[axis].u, alone.u) << count << " axes, axis " << axis + 1;
    }
    // The axes moved by their own amounts (0.02 rad apart): the last sample sits near each end,
    // within the ~0.2 mrad the fuzzy law leaves under the paper's disturbance.
    for (std::size_t axis = 0; axis < count; ++axis)
      EXPECT_NEAR(r.trace.legs[axis].position.back(), 0.02 * static_cast<double>(axis + 1), 1e-3);
  }
}

// The robot loop on N axes sizes its buffers before the first sample: a run ten times longer
// allocates exactly as often, for N = 1, 3 and 6.
TEST(MechanismKinds, TheLoopOnAnyNumberOfAxesAllocatesNothingPerSample) {
  for (const std::size_t count : {std::size_t{1}, std::size_t{3}, std::size_t{6}}) {
    auto allocations_for = [&](double duration) {
      Scenario s = axes_scenario(count);
      std::get<JointMotion>(s.motion).duration_s = duration;
      const auto mechanism = make_mechanism(s.mechanism);
      const auto references =
          std::make_shared<const ReferenceTable>(mechanism->references(s.motion, s.simulation.sample_time_s));
      const auto law = make_controller(ControllerKind::fuzzy, s);
      ReducedTruth truth(s.plant, s.simulation.sample_time_s, count);
      test::AllocationCounter counter;
      const Trace trace = simulate_robot(mechanism, references, truth, s.disturbance, *law, s.simulation);
      EXPECT_EQ(trace.legs.size(), count);
      return counter.allocations();
    };
    EXPECT_EQ(allocations_for(10.0), allocations_for(1.0)) << count << " axes";
  }
}

// The minimum-jerk move y = y0 + (y1 - y0)(10 s^3 - 15 s^4 + 6 s^5), s = (t - t0) / T: at the
// middle y is halfway, y' = 15/8 (y1 - y0)/T, y'' = 0 and y''' = -30 (y1 - y0)/T^3 (by hand:
// s'' = (60 s - 180 s^2 + 120 s^3)/T^2 = 0 at s = 1/2, s''' = (60 - 360 s + 360 s^2)/T^3 = -30/T^3).
TEST(JointMotion, ItsReferencesAreTheTimeScalingsClosedForms) {
  const JointMotion move{.start = {0.5, -1.0}, .end = {1.5, 1.0}, .duration_s = 2.0, .rest_before_s = 0.5,
                         .rest_after_s = 0.5};
  const ReferenceTable table = sample_joint_motion(move, 0.25);
  ASSERT_EQ(table.legs.size(), 2u);
  ASSERT_EQ(table.time_s.size(), 13u);  // 3 s at 0.25 s, both ends
  EXPECT_TRUE(table.task_position_m.empty());
  const std::size_t middle = 6;  // t = 1.5 s, s = 1/2
  for (std::size_t axis = 0; axis < 2; ++axis) {
    const double travel = move.end[axis] - move.start[axis];
    const JointReference& r = table.legs[axis][middle];
    EXPECT_NEAR(r.position, move.start[axis] + 0.5 * travel, 1e-15);
    EXPECT_NEAR(r.velocity, 15.0 / 8.0 * travel / 2.0, 1e-14);
    EXPECT_NEAR(r.acceleration, 0.0, 1e-13);
    EXPECT_NEAR(r.jerk, -30.0 * travel / 8.0, 1e-12);
    EXPECT_EQ(table.legs[axis].front().position, move.start[axis]);  // at rest, exactly
    EXPECT_EQ(table.legs[axis].back().position, move.end[axis]);
    EXPECT_EQ(table.legs[axis].back().velocity, 0.0);
  }
}

TEST(MechanismKinds, WhatAKindCannotDoIsOneLineNamingTheKey) {
  Scenario task_move = axes_scenario(2);
  task_move.motion = PointToPointMotion{};
  EXPECT_THAT(input_error_of([&] { validate(task_move); }), HasSubstr("motion: independent axes have no end point"));
  Scenario short_list = axes_scenario(2);
  std::get<JointMotion>(short_list.motion).end = {0.1};
  EXPECT_EQ(input_error_of([&] { validate(short_list); }), "motion.end: 1 values for 2 axes (one per axis)");
  Scenario coupled = axes_scenario(1);
  coupled.truth.kind = TruthKind::mechanism;
  EXPECT_THAT(input_error_of([&] { validate(coupled); }), HasSubstr("truth.kind: mechanism: the axes mechanism"));
  Scenario none = axes_scenario(1);
  none.mechanism = AxesSpec{.count = 0};
  EXPECT_THAT(input_error_of([&] { validate(none); }), HasSubstr("mechanism.count: expected a whole number from 1"));
  Scenario extras = axes_scenario(2);
  extras.truth.extras.resize(3);
  EXPECT_EQ(input_error_of([&] { validate(extras); }), "truth.extras: 3 entries for 2 axes (one per axis)");
  // A run that diverges names the servo as its mechanism does: an axis, not a leg.
  Scenario diverging = axes_scenario(2);
  diverging.simulation.divergence_limit_rad = 1e-9;
  try {
    (void)run(diverging, ControllerKind::classic);
    ADD_FAILURE() << "expected the run to diverge";
  } catch (const SimulationDiverged& error) {
    EXPECT_THAT(error.what(), ::testing::StartsWith("axis "));
  }
  // The study's end-point analyses need the planar robot, and say so.
  EXPECT_THAT(input_error_of([&] { (void)axes_scenario(1).geometry(); }), HasSubstr("needs the planar_3rrr"));
}

// The feedforward that makes the plant follow y_d exactly is its inverse; on a rate plant
// (y''' + a1 y' = b0 u) it is (a1 v + y''') / b0. A minimum-jerk move of travel D over T has, at
// its middle, v = 15/8 D/T and y''' = -30 D/T^3: with a1/b0 = 40 V per rad/s, D = 0.4 rad and
// T = 2 s, u = 15 - 0.015 V. 10 V, two thirds of 15, is first reached where the speed is 2/3 of
// its peak: 30 s^2 (1 - s)^2 = 5/4, s (1 - s) = 1/sqrt(24), s = 0.2858, t = 0.5716 s (the jerk
// moves it by under a sample). The message names the axis, the first time and the peak.
TEST(ReferenceChecks, AReferenceBeyondTheActuatorIsNamedByAxisAndTime) {
  const ThirdOrderPlant rate{.a0 = 0.0, .a1 = 4000.0, .a2 = 0.0, .b0 = 100.0};
  const JointMotion move{.start = {0.0, 0.0}, .end = {0.1, 0.4}, .duration_s = 2.0, .rest_before_s = 0.0,
                         .rest_after_s = 0.0};
  const ReferenceTable table = sample_joint_motion(move, 1e-3);
  EXPECT_NEAR(feedforward_v(rate, table.legs[1][1000]), 40.0 * 15.0 / 8.0 * 0.4 / 2.0 - 30.0 * 0.4 / 8.0 / 100.0, 1e-9);
  EXPECT_FALSE(beyond_the_actuator(table, rate, 16.0, "axis").has_value());
  EXPECT_FALSE(beyond_the_actuator(table, rate, std::numeric_limits<double>::infinity(), "axis").has_value());
  const auto beyond = beyond_the_actuator(table, rate, 10.0, "axis");
  ASSERT_TRUE(beyond.has_value());
  EXPECT_THAT(*beyond, HasSubstr("motion: axis 2 needs |u| = "));  // axis 1 peaks at 3.75 V
  EXPECT_THAT(*beyond, HasSubstr("(and up to 14.985 V at t = 1 s)"));
  const double first = std::stod(beyond->substr(beyond->find(" V at t = ") + 10));
  EXPECT_NEAR(first, 0.5716, 1.5e-3);
}

// Waypoints [0] -> [0.1] -> [-0.05] in 1 s and 2 s with a dwell of 0.3 s after 0.5 s of rest:
// each segment is the minimum-jerk move between its points (at its middle y is the mean of its
// ends and v = 15/8 D/T), the dwell holds the waypoint, and the motion ends after 0.5 + 1 + 0.3
// + 2 + 0.4 = 4.2 s.
TEST(WaypointMotion, EachSegmentIsTheTimeScalingsMoveBetweenItsPoints) {
  const WaypointMotion motion{.points = {{0.0}, {0.1}, {-0.05}}, .durations_s = {1.0, 2.0}, .dwell_s = 0.3,
                              .rest_before_s = 0.5, .rest_after_s = 0.4};
  EXPECT_DOUBLE_EQ(motion.total_time_s(), 4.2);
  const ReferenceTable table = sample_joint_motion(motion, 1e-3);
  ASSERT_EQ(table.time_s.size(), 4201U);
  const auto at = [&](double t) { return table.legs[0][static_cast<std::size_t>(std::lround(t * 1e3))]; };
  EXPECT_NEAR(at(1.0).position, 0.05, 1e-15);
  EXPECT_NEAR(at(1.0).velocity, 15.0 / 8.0 * 0.1, 1e-12);
  EXPECT_NEAR(at(1.65).position, 0.1, 1e-15);  // dwelling
  EXPECT_EQ(at(1.65).velocity, 0.0);
  EXPECT_NEAR(at(2.8).position, 0.025, 1e-15);
  EXPECT_NEAR(at(2.8).velocity, 15.0 / 8.0 * -0.15 / 2.0, 1e-12);
  EXPECT_NEAR(at(4.2).position, -0.05, 1e-15);
  // Speed and acceleration are zero where a segment ends (1.5 s) and the next starts (1.8 s).
  for (const double t : {1.5, 1.501, 1.799, 1.8}) {
    EXPECT_NEAR(at(t).velocity, 0.0, 1e-12) << t;
    EXPECT_NEAR(at(t).acceleration, 0.0, 1e-12) << t;
  }
  EXPECT_THAT(input_error_of([&] { validate(WaypointMotion{.points = {{0.0}, {1.0}}, .durations_s = {1.0, 2.0}}, 1); }),
              HasSubstr("motion.durations_s: 2 durations for 1 segments"));
  EXPECT_THAT(input_error_of([&] { validate(WaypointMotion{.points = {{0.0}}, .durations_s = {}}, 1); }),
              HasSubstr("motion.waypoints: 1 points; a motion needs two or more"));
  EXPECT_THAT(input_error_of([&] { validate(WaypointMotion{.points = {{0.0}, {1.0, 2.0}}}, 1); }),
              HasSubstr("motion.waypoints[1]: 2 values for 1 axes"));
}

// The end point's waypoints on the paper's robot: inside each segment its references are those of
// that segment as a point-to-point move (trajectory.hpp's closed form), to rounding; a waypoint
// out of reach is one line naming the leg and the time it is reached.
TEST(WaypointMotion, TheEndPointsWaypointsAreItsPointToPointMovesInTurn) {
  const Planar3rrr robot(RobotGeometry::paper());
  const WaypointMotion square{.points = {{0.25, 0.25}, {0.30, 0.25}, {0.30, 0.30}}, .durations_s = {1.0, 1.0},
                              .dwell_s = 0.2, .rest_before_s = 0.1, .rest_after_s = 0.1, .task_space = true};
  robot.validate_motion(square);
  const ReferenceTable table = robot.references(square, 1e-3);
  const PointToPointMotion second{.start_m = {0.30, 0.25}, .end_m = {0.30, 0.30}, .duration_s = 1.0,
                                  .rest_before_s = 1.3, .rest_after_s = 0.1};
  const ReferenceTable alone = robot.references(second, 1e-3);
  for (const std::size_t k : {1300U, 1650U, 2300U, 2400U})
    for (std::size_t leg = 0; leg < 3; ++leg) {
      EXPECT_NEAR(table.legs[leg][k].position, alone.legs[leg][k].position, 1e-14);
      EXPECT_NEAR(table.legs[leg][k].jerk, alone.legs[leg][k].jerk, 1e-9 * std::abs(alone.legs[leg][k].jerk) + 1e-12);
    }
  WaypointMotion far = square;
  far.points[2] = {0.30, 0.95};
  EXPECT_THAT(input_error_of([&] { robot.validate_motion(far); }), ::testing::ContainsRegex("^motion: leg [123] at t = 2\\.[0-9]+ s: "));
}

//! The record a planner would write of `move` (rests of zero): C at 1 kHz, from t = 0 to T.
RecordedMotion record_of(const PointToPointMotion& move) {
  std::vector<double> t;
  std::vector<std::vector<double>> xy(2);
  for (std::size_t k = 0; static_cast<double>(k) * 1e-3 <= move.duration_s + 1e-12; ++k) {
    t.push_back(static_cast<double>(k) * 1e-3);
    const TaskSample c = task_sample(move, t.back());
    xy[0].push_back(c.position_m.x());
    xy[1].push_back(c.position_m.y());
  }
  return {.curve = std::make_shared<const ReferenceSpline>(t, xy, ReferenceSmoothing{}, "path.csv"), .task_space = true,
          .source = "path.csv"};
}

// The paper's move without rests is a quintic in x and y: recorded at 1 kHz and read back through
// the spline, its references are those of the closed form (trajectory.hpp's Taylor<3> IK on the
// time scaling), to each derivative's 1e-6 of its largest value. Two computations: one exact in
// the scaling, one from samples only. Within 10 ms of either end the jerk's floor is higher: the
// record's own rounding (1e-16 of C's 0.3 m) reaches y''' there multiplied by about 100 / h^3, as
// the not-a-knot end pieces span three intervals; there the bound is 3e-5.
TEST(RecordedMotion, ARecordOfThePapersMoveGivesTheLegsTheMovesOwnReferences) {
  // In 1 s, not the study's 10: rounding's floor (about 2e-7 m/s^3 on C''' inside) is then 1e-6
  // of a jerk of 3 m/s^3; over 2 s it would be 2e-6 of the eighth of that.
  const PointToPointMotion move{.duration_s = 1.0, .rest_before_s = 0.0, .rest_after_s = 0.0};
  const Planar3rrr robot(RobotGeometry::paper());
  const ReferenceTable exact = robot.references(move, 1e-3);
  const ReferenceTable recorded = robot.references(record_of(move), 1e-3);
  ASSERT_EQ(recorded.time_s.size(), exact.time_s.size());
  const std::size_t n = exact.time_s.size();
  for (std::size_t leg = 0; leg < 3; ++leg) {
    std::array<double, 4> peak{}, inside{}, ends{};
    for (std::size_t k = 0; k < n; ++k) {
      const JointReference &a = exact.legs[leg][k], &b = recorded.legs[leg][k];
      const std::array<double, 4> va{a.position - exact.legs[leg][0].position, a.velocity, a.acceleration, a.jerk};
      const std::array<double, 4> vb{b.position - exact.legs[leg][0].position, b.velocity, b.acceleration, b.jerk};
      std::array<double, 4>& error = k >= 10 && k + 10 < n ? inside : ends;
      for (std::size_t d = 0; d < 4; ++d) {
        peak[d] = std::max(peak[d], std::abs(va[d]));
        error[d] = std::max(error[d], std::abs(va[d] - vb[d]));
      }
    }
    for (std::size_t d = 0; d < 4; ++d) {
      EXPECT_LT(inside[d], 1e-6 * peak[d]) << "leg " << leg + 1 << ", derivative " << d;
      EXPECT_LT(ends[d], (d == 3 ? 3e-5 : 1e-6) * peak[d]) << "leg " << leg + 1 << ", derivative " << d << " near the ends";
    }
  }
  EXPECT_NEAR(recorded.task_position_m[500].x(), exact.task_position_m[500].x(), 1e-12);
}

TEST(RecordedMotion, AnUnreachablePointOfARecordIsOneLineNamingTheLegAndTheTime) {
  // Through (600, 600) mm, beyond every leg's reach, at the move's middle.
  const Planar3rrr robot(RobotGeometry::paper());
  const PointToPointMotion far{.start_m = {0.25, 0.25}, .end_m = {0.95, 0.95}, .duration_s = 1.0, .rest_before_s = 0.0,
                               .rest_after_s = 0.0};
  const std::string message = input_error_of([&] { robot.validate_motion(record_of(far)); });
  EXPECT_THAT(message, HasSubstr("motion: leg "));
  EXPECT_THAT(message, HasSubstr(" s: point ("));
  // A record per leg is refused on a mechanism whose legs must meet at one end point.
  RecordedMotion joints = record_of(PointToPointMotion{.duration_s = 1.0, .rest_before_s = 0.0, .rest_after_s = 0.0});
  joints.task_space = false;
  EXPECT_THAT(input_error_of([&] { robot.validate_motion(joints); }), HasSubstr("three legs drive two coordinates"));
  // And an end point's path on independent axes.
  const IndependentAxes axes(2);
  EXPECT_THAT(input_error_of([&] { axes.validate_motion(record_of(far)); }), HasSubstr("independent axes have no end point"));
}

}  // namespace
}  // namespace fsmc
