// Task-space motion and joint references: exact ends, derivatives that are derivatives, rest
// phases that rest, and paths that the legs can follow.
#include "fsmc/core/trajectory.hpp"

#include <cmath>
#include <functional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fsmc/core/errors.hpp"
#include "support/allocation_counter.hpp"

namespace fsmc {
namespace {

using ::testing::HasSubstr;

constexpr std::array scalings{TimeScaling::minimum_jerk, TimeScaling::minimum_snap};

//! Eighth-order central difference f'(t): truncation ~h^8 f^(9), exact for degree <= 8.
double derivative_fd(const std::function<double(double)>& f, double t, double h) {
  static constexpr std::array<double, 4> w{4.0 / 5, -1.0 / 5, 4.0 / 105, -1.0 / 280};
  double sum = 0.0;
  for (int j = 1; j <= 4; ++j)
    sum += w[static_cast<std::size_t>(j - 1)] * (f(t + j * h) - f(t - j * h));
  return sum / h;
}

void expect_message(const std::function<void()>& call, const std::string& message) {
  try {
    call();
    ADD_FAILURE() << "no InputError, expected: " << message;
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(message));
  }
}

TEST(PointToPointMotion, DefaultsAreThePapersPathAndTotalTimeSumsThePhases) {
  const PointToPointMotion motion;
  EXPECT_EQ(motion.start_m, Vec2(0.25, 0.25));
  EXPECT_EQ(motion.end_m, Vec2(0.30, 0.30));
  EXPECT_EQ(motion.time_scaling, TimeScaling::minimum_jerk);
  EXPECT_EQ(motion.total_time_s(), 11.5);
  EXPECT_NO_THROW(validate(motion));
}

TEST(PointToPointMotion, ValidateNamesTheField) {
  auto with = [](auto change) {
    PointToPointMotion m;
    change(m);
    return m;
  };
  expect_message([&] { validate(with([](auto& m) { m.duration_s = 0.0; })); },
                 "motion.duration_s must be > 0 (got 0)");
  expect_message([&] { validate(with([](auto& m) { m.duration_s = NAN; })); },
                 "motion.duration_s must be > 0");
  expect_message([&] { validate(with([](auto& m) { m.rest_before_s = -1.0; })); },
                 "motion.rest_before_s must be >= 0 (got -1)");
  expect_message([&] { validate(with([](auto& m) { m.rest_after_s = INFINITY; })); },
                 "motion.rest_after_s must be >= 0");
  expect_message([&] { validate(with([](auto& m) { m.start_m.x() = NAN; })); },
                 "motion.start_m must be finite");
  expect_message([&] { validate(with([](auto& m) { m.end_m.y() = -INFINITY; })); },
                 "motion.end_m must be finite");
  expect_message(
      [&] { validate(with([](auto& m) { m.time_scaling = static_cast<TimeScaling>(7); })); },
      "motion.time_scaling must be minimum_jerk or minimum_snap (got 7)");
  expect_message([&] { (void)task_sample(with([](auto& m) { m.duration_s = -2.0; }), 1.0); },
                 "motion.duration_s");
  expect_message([] { (void)task_sample(PointToPointMotion{}, NAN); }, "t must be finite");
}

TEST(TimeScaling, MeetsItsBoundaryConditionsExactly) {
  for (const TimeScaling scaling : scalings) {
    const Taylor<4> at_start = time_scaling(scaling, Taylor<4>::variable(0.0));
    const Taylor<4> at_end = time_scaling(scaling, Taylor<4>::variable(1.0));
    EXPECT_EQ(at_start.c[0], 0.0);
    EXPECT_EQ(at_end.c[0], 1.0);
    for (int k = 1; k <= 2; ++k) {
      EXPECT_EQ(at_start.derivative(k), 0.0) << k;
      EXPECT_EQ(at_end.derivative(k), 0.0) << k;
    }
    if (scaling == TimeScaling::minimum_snap) {
      EXPECT_EQ(at_start.derivative(3), 0.0);
      EXPECT_EQ(at_end.derivative(3), 0.0);
    } else {
      // The quintic's jerk does not vanish at the ends: s''' = 60 - 360 tau + 360 tau^2.
      EXPECT_EQ(at_start.derivative(3), 60.0);
      EXPECT_EQ(at_end.derivative(3), 60.0);
    }
  }
}

TEST(TimeScaling, MatchesTheClosedFormVelocityProfiles) {
  // minimum_jerk s' = 30 tau^2 (1 - tau)^2, minimum_snap s' = 140 tau^3 (1 - tau)^3.
  for (double tau = 0.0; tau <= 1.0; tau += 0.05) {
    const double u = tau * (1.0 - tau);
    const auto t = Taylor<1>::variable(tau);
    EXPECT_NEAR(time_scaling(TimeScaling::minimum_jerk, t).c[1], 30.0 * u * u, 1e-13);
    EXPECT_NEAR(time_scaling(TimeScaling::minimum_snap, t).c[1], 140.0 * u * u * u, 1e-13);
  }
}

TEST(TimeScaling, IsPointSymmetricAboutItsMidpoint) {
  for (const TimeScaling scaling : scalings) {
    for (double tau = 0.0; tau <= 1.0; tau += 0.03) {
      const double s = time_scaling(scaling, Taylor<0>::constant(tau)).c[0];
      const double mirror = time_scaling(scaling, Taylor<0>::constant(1.0 - tau)).c[0];
      EXPECT_NEAR(s + mirror, 1.0, 1e-14);
    }
  }
}

TEST(TaskSample, HitsTheEndsWithZeroVelocityAndAcceleration) {
  for (const TimeScaling scaling : scalings) {
    const PointToPointMotion motion{.time_scaling = scaling};
    const TaskSample start = task_sample(motion, motion.rest_before_s);
    const TaskSample end = task_sample(motion, motion.rest_before_s + motion.duration_s);
    EXPECT_EQ(start.position_m, motion.start_m);
    EXPECT_EQ(end.position_m, motion.end_m);
    EXPECT_EQ(start.velocity_m_s, Vec2::Zero());
    EXPECT_EQ(start.acceleration_m_s2, Vec2::Zero());
    EXPECT_EQ(end.velocity_m_s, Vec2::Zero());
    EXPECT_EQ(end.acceleration_m_s2, Vec2::Zero());
    const double jerk_scale = (motion.end_m - motion.start_m).norm() / std::pow(10.0, 3);
    if (scaling == TimeScaling::minimum_snap) {
      EXPECT_EQ(start.jerk_m_s3, Vec2::Zero());
      EXPECT_EQ(end.jerk_m_s3, Vec2::Zero());
    } else {
      EXPECT_NEAR(start.jerk_m_s3.norm(), 60.0 * jerk_scale, 1e-15);
      EXPECT_NEAR(end.jerk_m_s3.norm(), 60.0 * jerk_scale, 1e-15);
    }
  }
}

TEST(TaskSample, FollowsTheStraightSegment) {
  const PointToPointMotion motion{.end_m = {0.31, 0.27}};
  const Vec2 direction = (motion.end_m - motion.start_m).normalized();
  for (double t = 0.0; t <= motion.total_time_s(); t += 0.37) {
    const TaskSample s = task_sample(motion, t);
    const double along = (s.position_m - motion.start_m).dot(direction);
    EXPECT_NEAR((s.position_m - motion.start_m - along * direction).norm(), 0.0, 1e-16);
    EXPECT_NEAR(std::abs(s.velocity_m_s.dot(direction)), s.velocity_m_s.norm(), 1e-16);
  }
}

TEST(TaskSample, EachDerivativeMatchesAFiniteDifferenceOfTheOneBelow) {
  for (const TimeScaling scaling : scalings) {
    const PointToPointMotion motion{.time_scaling = scaling};
    const double h = 1e-2;
    for (const double t : {0.9, 2.3, 5.5, 8.1, 10.2}) {
      for (int axis = 0; axis < 2; ++axis) {
        auto position = [&](double u) { return task_sample(motion, u).position_m[axis]; };
        auto velocity = [&](double u) { return task_sample(motion, u).velocity_m_s[axis]; };
        auto acceleration = [&](double u) {
          return task_sample(motion, u).acceleration_m_s2[axis];
        };
        const TaskSample s = task_sample(motion, t);
        // The polynomial has degree <= 7: the stencil is exact, only rounding (~1e-16 / h) is left.
        EXPECT_NEAR(s.velocity_m_s[axis], derivative_fd(position, t, h), 1e-13);
        EXPECT_NEAR(s.acceleration_m_s2[axis], derivative_fd(velocity, t, h), 1e-13);
        EXPECT_NEAR(s.jerk_m_s3[axis], derivative_fd(acceleration, t, h), 1e-13);
      }
    }
  }
}

TEST(TaskSample, RestsBeforeAndAfterTheMove) {
  const PointToPointMotion motion;
  for (const double t : {-3.0, 0.0, 0.2, 0.4999}) {
    const TaskSample s = task_sample(motion, t);
    EXPECT_EQ(s.position_m, motion.start_m) << t;
    EXPECT_EQ(s.velocity_m_s, Vec2::Zero()) << t;
    EXPECT_EQ(s.acceleration_m_s2, Vec2::Zero()) << t;
    EXPECT_EQ(s.jerk_m_s3, Vec2::Zero()) << t;
  }
  for (const double t : {10.5001, 11.0, 11.5, 40.0}) {
    const TaskSample s = task_sample(motion, t);
    EXPECT_EQ(s.position_m, motion.end_m) << t;
    EXPECT_EQ(s.velocity_m_s, Vec2::Zero()) << t;
    EXPECT_EQ(s.acceleration_m_s2, Vec2::Zero()) << t;
    EXPECT_EQ(s.jerk_m_s3, Vec2::Zero()) << t;
  }
}

TEST(JointReferences, PositionIsTheInverseKinematicsOfTheTaskPosition) {
  const ParallelRobot robot(RobotGeometry::paper());
  const PointToPointMotion motion;
  for (double t = 0.0; t <= motion.total_time_s(); t += 0.25) {
    const auto refs = joint_references(robot, motion, t);
    const Eigen::Vector3d theta = robot.inverse(task_sample(motion, t).position_m);
    for (int i = 0; i < 3; ++i)
      EXPECT_DOUBLE_EQ(refs[static_cast<std::size_t>(i)].position, theta[i]);
  }
}

TEST(JointReferences, VelocityIsTheJacobianTimesTheTaskVelocity) {
  const ParallelRobot robot(RobotGeometry::paper());
  const PointToPointMotion motion{.time_scaling = TimeScaling::minimum_snap};
  for (const double t : {1.0, 4.0, 7.5}) {
    const TaskSample s = task_sample(motion, t);
    const Eigen::Vector3d expected = robot.joint_jacobian(s.position_m) * s.velocity_m_s;
    const auto refs = joint_references(robot, motion, t);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(refs[static_cast<std::size_t>(i)].velocity, expected[i], 1e-15);
    }
  }
}

//! Each derivative of every leg against an eighth-order difference of the one below, within
//! tolerance[k] for derivative k + 1.
void expect_consistent_derivatives(const ParallelRobot& robot, const PointToPointMotion& motion,
                                   const std::vector<double>& times, double h,
                                   const std::array<double, 3>& tolerance) {
  for (const double t : times) {
    const auto refs = joint_references(robot, motion, t);
    for (std::size_t i = 0; i < 3; ++i) {
      auto at = [&](double u) { return joint_references(robot, motion, u)[i]; };
      const double fd_velocity = derivative_fd([&](double u) { return at(u).position; }, t, h);
      const double fd_acceleration = derivative_fd([&](double u) { return at(u).velocity; }, t, h);
      const double fd_jerk = derivative_fd([&](double u) { return at(u).acceleration; }, t, h);
      EXPECT_NEAR(refs[i].velocity, fd_velocity, tolerance[0]) << "leg " << i + 1 << ", t " << t;
      EXPECT_NEAR(refs[i].acceleration, fd_acceleration, tolerance[1])
          << "leg " << i + 1 << ", t " << t;
      EXPECT_NEAR(refs[i].jerk, fd_jerk, tolerance[2]) << "leg " << i + 1 << ", t " << t;
      // The derivatives are not trivially zero: the check has something to compare.
      EXPECT_GT(std::abs(refs[i].velocity), 100 * tolerance[0]) << "leg " << i + 1 << ", t " << t;
    }
  }
}

TEST(JointReferences, EachDerivativeMatchesAFiniteDifferenceOfTheOneBelow) {
  const ParallelRobot robot(RobotGeometry::paper());
  for (const TimeScaling scaling : scalings) {
    const PointToPointMotion motion{.time_scaling = scaling};
    expect_consistent_derivatives(robot, motion, {1.3, 3.0, 5.5, 7.9, 9.6}, 1e-2,
                                  {1e-12, 1e-12, 1e-12});
  }
}

TEST(JointReferences, HoldStillDuringTheRestPhases) {
  const ParallelRobot robot(RobotGeometry::paper());
  const PointToPointMotion motion{.time_scaling = TimeScaling::minimum_snap};
  const Eigen::Vector3d start = robot.inverse(motion.start_m);
  const Eigen::Vector3d end = robot.inverse(motion.end_m);
  for (const double t : {0.0, 0.3, 10.6, 11.5}) {
    const auto refs = joint_references(robot, motion, t);
    const Eigen::Vector3d& expected = t < 1.0 ? start : end;
    for (int i = 0; i < 3; ++i) {
      const JointReference& r = refs[static_cast<std::size_t>(i)];
      EXPECT_EQ(r.position, expected[i]);
      EXPECT_EQ(r.velocity, 0.0);
      EXPECT_EQ(r.acceleration, 0.0);
      EXPECT_EQ(r.jerk, 0.0);
    }
  }
}

TEST(JointReferences, AllocateNothing) {
  const ParallelRobot robot(RobotGeometry::paper());
  const PointToPointMotion motion;
  std::array<JointReference, 3> refs{};
  TaskSample sample;
  const test::AllocationCounter counter;
  refs = joint_references(robot, motion, 4.2);
  sample = task_sample(motion, 4.2);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_NE(refs[0].velocity, 0.0);
  EXPECT_NE(sample.velocity_m_s.x(), 0.0);
}

TEST(JointReferences, UnreachablePointThrowsNamingTheLeg) {
  const ParallelRobot robot(RobotGeometry::paper());
  const PointToPointMotion motion{.end_m = {0.6, 0.25}};
  expect_message([&] { (void)joint_references(robot, motion, 20.0); },
                 "leg 1: point (600.0, 250.0) mm is 600.0 mm from A1, beyond its reach 488.0 mm");
}

TEST(JointReferences, ThePapersTenMinuteMotionWorksToo) {
  // The paper moves in 10 minutes: derivatives are 60^k times smaller, the law is the same.
  const ParallelRobot robot(RobotGeometry::paper());
  for (const TimeScaling scaling : scalings) {
    const PointToPointMotion motion{.duration_s = 600.0, .time_scaling = scaling};
    expect_consistent_derivatives(robot, motion, {60.0, 250.0, 300.5, 480.0, 590.0}, 0.6,
                                  {1e-14, 1e-16, 1e-18});
    const auto end = joint_references(robot, motion, motion.total_time_s());
    const Eigen::Vector3d expected = robot.inverse(motion.end_m);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(end[static_cast<std::size_t>(i)].position, expected[i]);
  }
  const PointToPointMotion motion{.duration_s = 600.0};
  const ReferenceTable table = sample_references(robot, motion, 0.01);
  ASSERT_EQ(table.time_s.size(), 60151u);
  EXPECT_DOUBLE_EQ(table.time_s.back(), 601.5);
  EXPECT_EQ(table.task_position_m.back(), motion.end_m);
}

TEST(ReferenceTable, SamplesEveryLegAtMultiplesOfTheSampleTime) {
  const ParallelRobot robot(RobotGeometry::paper());
  const PointToPointMotion motion{.time_scaling = TimeScaling::minimum_snap};
  const double h = 1e-3;
  const ReferenceTable table = sample_references(robot, motion, h);
  const std::size_t n = 11500;
  EXPECT_EQ(table.sample_time_s, h);
  ASSERT_EQ(table.time_s.size(), n + 1);
  ASSERT_EQ(table.task_position_m.size(), n + 1);
  ASSERT_EQ(table.task_velocity_m_s.size(), n + 1);
  for (const auto& leg : table.legs) ASSERT_EQ(leg.size(), n + 1);
  EXPECT_EQ(table.time_s.front(), 0.0);
  EXPECT_DOUBLE_EQ(table.time_s.back(), motion.total_time_s());
  // Every sample, the rests before and after the move included (sample_references evaluates each
  // rest once; joint_references evaluates every instant on its own).
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * h;
    EXPECT_EQ(table.time_s[k], t);
    const TaskSample s = task_sample(motion, t);
    EXPECT_EQ(table.task_position_m[k], s.position_m);
    EXPECT_EQ(table.task_velocity_m_s[k], s.velocity_m_s);
    const auto refs = joint_references(robot, motion, t);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(table.legs[i][k].position, refs[i].position);
      EXPECT_EQ(table.legs[i][k].velocity, refs[i].velocity);
      EXPECT_EQ(table.legs[i][k].acceleration, refs[i].acceleration);
      EXPECT_EQ(table.legs[i][k].jerk, refs[i].jerk);
    }
  }
}

TEST(ReferenceTable, RoundsTheSampleCountWhenTheStepDoesNotDivideTheTotalTime) {
  const ParallelRobot robot(RobotGeometry::paper());
  const PointToPointMotion motion;
  // 11.5 s / 0.3 s = 38.33: 38 steps, the last sample 0.1 s before the end.
  const ReferenceTable table = sample_references(robot, motion, 0.3);
  ASSERT_EQ(table.time_s.size(), 39u);
  EXPECT_DOUBLE_EQ(table.time_s.back(), 38 * 0.3);
}

TEST(ReferenceTable, RejectsBadSampleTimes) {
  const ParallelRobot robot(RobotGeometry::paper());
  const PointToPointMotion motion;
  expect_message([&] { (void)sample_references(robot, motion, 0.0); },
                 "sample_time_s must be > 0 and finite (got 0)");
  expect_message([&] { (void)sample_references(robot, motion, -1e-3); },
                 "sample_time_s must be > 0 and finite");
  expect_message([&] { (void)sample_references(robot, motion, NAN); },
                 "sample_time_s must be > 0 and finite");
  expect_message([&] { (void)sample_references(robot, motion, 12.0); },
                 "sample_time_s must not exceed the motion's total time 11.5 s (got 12)");
  expect_message([&] { (void)sample_references(robot, motion, 1e-12); }, "more than the");
  expect_message([&] { (void)sample_references(robot, PointToPointMotion{.duration_s = 0}, 1e-3); },
                 "motion.duration_s must be > 0");
}

TEST(ReferenceTable, RejectsAnEndOutOfReachNamingTheLegTheTimeAndTheDistance) {
  const ParallelRobot robot(RobotGeometry::paper());
  const PointToPointMotion motion{.end_m = {0.6, 0.25}};
  expect_message([&] { (void)sample_references(robot, motion, 1e-3); },
                 "leg 1 at t = 10.500 s: point (600.0, 250.0) mm is 600.0 mm from A1, beyond its "
                 "reach 488.0 mm");
}

TEST(ReferenceTable, FindsAPassTooCloseToABaseEvenBetweenSamples) {
  // Leg 1 reaches 100..500 mm from A1(0, 250); the path passes 50 mm from A1 at its middle while
  // both ends are 158 mm away. With one step the samples are the ends only: the whole-path check
  // must still see the middle.
  RobotGeometry g = RobotGeometry::paper();
  g.legs[0].proximal_m = 0.3;
  g.legs[0].distal_m = 0.2;
  for (std::size_t i : {std::size_t{1}, std::size_t{2}})
    g.legs[i].proximal_m = g.legs[i].distal_m = 0.3;
  const ParallelRobot robot(g);
  const PointToPointMotion motion{.start_m = {0.05, 0.1}, .end_m = {0.05, 0.4}};
  EXPECT_NO_THROW((void)joint_references(robot, motion, 0.0));
  EXPECT_NO_THROW((void)joint_references(robot, motion, motion.total_time_s()));
  const std::string message =
      "leg 1 at t = 5.500 s: point (50.0, 250.0) mm is 50.0 mm from A1, inside its minimum reach "
      "100.0 mm";
  expect_message([&] { (void)sample_references(robot, motion, motion.total_time_s()); }, message);
  expect_message([&] { validate_path(robot, motion); }, message);
}

TEST(ReferenceTable, PassesThePapersPath) {
  const ParallelRobot robot(RobotGeometry::paper());
  EXPECT_NO_THROW(validate_path(robot, PointToPointMotion{}));
  EXPECT_NO_THROW(
      validate_path(robot, PointToPointMotion{.start_m = {0.3, 0.3}, .end_m = {0.3, 0.3}}));
}

}  // namespace
}  // namespace fsmc
