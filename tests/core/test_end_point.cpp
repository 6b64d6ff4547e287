// The closed-form end point (ParallelRobot::end_point) and the joint Jacobian at the actual
// angles, checked against independent sources: the inverse kinematics round trip, the
// Gauss-Newton forward kinematics from a nearby guess, the least-squares optimality condition,
// the inverse-kinematics Jacobian and finite differences; and the poses where neither exists.
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "fsmc/core/kinematics.hpp"
#include "support/allocation_counter.hpp"

namespace fsmc {
namespace {

//! Random points every leg of the paper's robot reaches with its links well away from aligned,
//! inside the region the paper's motion crosses and around it.
std::vector<Vec2> random_reachable_points(const ParallelRobot& robot, std::size_t count) {
  std::mt19937_64 random(20240612);
  std::uniform_real_distribution<double> x(0.15, 0.40);
  std::uniform_real_distribution<double> y(0.10, 0.40);
  std::vector<Vec2> points;
  while (points.size() < count) {
    const Vec2 c{x(random), y(random)};
    bool ok = true;
    for (int i = 0; i < 3 && ok; ++i) {
      const LegReach reach = robot.leg_reach(i, c);
      ok = reach.status == LegStatus::reachable && reach.sin_elbow > 0.3;
    }
    if (ok) points.push_back(c);
  }
  return points;
}

TEST(EndPoint, InverseKinematicsRoundTripsExactlyWhenTheLegsMeet) {
  const ParallelRobot robot(RobotGeometry::paper());
  for (const Vec2& c : random_reachable_points(robot, 2000)) {
    const ForwardSolution fk = robot.end_point(robot.elbows(robot.inverse(c)));
    EXPECT_TRUE(fk.converged) << c.transpose();
    EXPECT_LT((fk.point_m - c).norm(), 1e-12) << c.transpose();
    EXPECT_LT(fk.residual_m, 1e-13) << c.transpose();
    // The linear solution is already the point: one polishing step confirms it.
    EXPECT_LE(fk.iterations, 2) << c.transpose();
  }
}

TEST(EndPoint, AgreesWithGaussNewtonFromANearbyGuessOnAnglesThatDoNotQuiteMeet) {
  // Independent legs: each angle off by up to 1e-4 rad (far more than a run's errors), so the
  // three circles miss each other by tens of micrometres and the fit is a true least-squares one.
  const ParallelRobot robot(RobotGeometry::paper());
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> offset(-1e-4, 1e-4);
  for (const Vec2& c : random_reachable_points(robot, 2000)) {
    const Eigen::Vector3d theta = robot.inverse(c) + Eigen::Vector3d(offset(random), offset(random), offset(random));
    const ForwardSolution closed = robot.end_point(robot.elbows(theta));
    const ForwardSolution newton = robot.forward(theta, c);
    ASSERT_TRUE(newton.converged);
    EXPECT_TRUE(closed.converged) << c.transpose();
    EXPECT_LT((closed.point_m - newton.point_m).norm(), 1e-12) << c.transpose();
    EXPECT_NEAR(closed.residual_m, newton.residual_m, 1e-15) << c.transpose();
    // Inconsistent circles converge linearly (rate ~ misfit / link), still in a few steps.
    EXPECT_LE(closed.iterations, 5) << c.transpose();
  }
}

TEST(EndPoint, AnglesThatDoNotMeetGiveTheLeastSquaresPointAndItsResidual) {
  const ParallelRobot robot(RobotGeometry::paper());
  const Vec2 c{0.28, 0.26};
  Eigen::Vector3d theta = robot.inverse(c);
  theta[1] += 0.01;  // moves B_2 by 2.4 mm
  const ForwardSolution fk = robot.end_point(robot.elbows(theta));
  EXPECT_TRUE(fk.converged);
  // At the least-squares point the gradient sum_i n_i f_i vanishes; the residual is the rms misfit.
  Vec2 gradient = Vec2::Zero();
  double sum_squares = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Vec2 e = fk.point_m - robot.elbow_point(i, theta[i]);
    const double f = e.norm() - 0.244;
    gradient += e.normalized() * f;
    sum_squares += f * f;
  }
  EXPECT_LT(gradient.norm(), 1e-12);
  EXPECT_NEAR(fk.residual_m, std::sqrt(sum_squares / 3), 1e-15);
  EXPECT_GT(fk.residual_m, 1e-4);
}

TEST(EndPoint, ElbowsAreTheElbowPointsAndTheLinkDirections) {
  const ParallelRobot robot(RobotGeometry::paper());
  const Eigen::Vector3d theta(0.3, 2.1, -1.9);
  const ElbowPoints e = robot.elbows(theta);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(e.point_m[static_cast<std::size_t>(i)], robot.elbow_point(i, theta[i]));
    EXPECT_NEAR(e.direction[static_cast<std::size_t>(i)].norm(), 1.0, 1e-15);
  }
  EXPECT_THROW((void)robot.elbows(Eigen::Vector3d(0.0, NAN, 0.0)), InputError);
}

TEST(EndPoint, CollinearElbowsHaveNoPoint) {
  // Bases on a line and every proximal link at 90 degrees: the elbows lie on y = p, the two linear
  // equations are parallel.
  RobotGeometry g = RobotGeometry::paper();
  g.legs[0].base_m = Vec2(0.0, 0.0);
  g.legs[1].base_m = Vec2(0.1, 0.0);
  g.legs[2].base_m = Vec2(0.2, 0.0);
  const ParallelRobot robot(g);
  const double up = 0.5 * std::numbers::pi;
  const ForwardSolution fk = robot.end_point(robot.elbows(Eigen::Vector3d(up, up, up)));
  EXPECT_FALSE(fk.converged);
  EXPECT_FALSE(fk.point_m.allFinite());
}

TEST(EndPoint, JacobianAtTheActualAnglesIsTheInverseKinematicsJacobianWhereTheLegsMeet) {
  const ParallelRobot robot(RobotGeometry::paper());
  for (const Vec2& c : random_reachable_points(robot, 500)) {
    const ElbowPoints e = robot.elbows(robot.inverse(c));
    Eigen::Matrix<double, 3, 2> j;
    ASSERT_EQ(robot.joint_jacobian(e, c, j), -1);
    // joint_jacobian(c) re-solves the inverse kinematics at c: a different route to the same rows.
    EXPECT_LT((j - robot.joint_jacobian(c)).cwiseAbs().maxCoeff(), 1e-10 * robot.joint_jacobian(c).norm())
        << c.transpose();
  }
  // And it is the derivative: fourth-order central differences of the inverse kinematics.
  const Vec2 c{0.27, 0.28};
  Eigen::Matrix<double, 3, 2> j;
  ASSERT_EQ(robot.joint_jacobian(robot.elbows(robot.inverse(c)), c, j), -1);
  const double h = 1e-5;
  for (int col = 0; col < 2; ++col) {
    const Vec2 d = h * Vec2::Unit(col);
    const Eigen::Vector3d fd =
        (-robot.inverse(c + 2 * d) + 8 * robot.inverse(c + d) - 8 * robot.inverse(c - d) + robot.inverse(c - 2 * d)) /
        (12 * h);
    EXPECT_LT((j.col(col) - fd).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(EndPoint, JacobianNamesTheLegWhoseLinksAreAligned) {
  // C at leg 1's full reach straight along +x from A_1 = (0, 250) mm: theta_1 = 0 puts B_1 on the
  // segment A_1 C, so the links are aligned; legs 2 and 3 reach C normally.
  const ParallelRobot robot(RobotGeometry::paper());
  const Vec2 c{0.488, 0.25};
  ASSERT_EQ(robot.leg_reach(1, c).status, LegStatus::reachable);
  ASSERT_EQ(robot.leg_reach(2, c).status, LegStatus::reachable);
  const Eigen::Vector3d theta(0.0, robot.inverse_leg(1, c), robot.inverse_leg(2, c));
  const ElbowPoints e = robot.elbows(theta);
  const ForwardSolution fk = robot.end_point(e);
  ASSERT_LT((fk.point_m - c).norm(), 1e-9);
  Eigen::Matrix<double, 3, 2> j;
  EXPECT_EQ(robot.joint_jacobian(e, fk.point_m, j), 0);
  // Turned a little away from aligned, leg 1 has its row again.
  const Eigen::Vector3d bent(0.05, theta[1], theta[2]);
  const ElbowPoints eb = robot.elbows(bent);
  EXPECT_EQ(robot.joint_jacobian(eb, robot.end_point(eb).point_m, j), -1);
}

TEST(EndPoint, AllocatesNothing) {
  const ParallelRobot robot(RobotGeometry::paper());
  const Eigen::Vector3d theta = robot.inverse(Vec2(0.27, 0.27)) + Eigen::Vector3d(1e-5, -1e-5, 2e-5);
  Eigen::Matrix<double, 3, 2> j;
  const test::AllocationCounter counter;
  const ElbowPoints e = robot.elbows(theta);
  const ForwardSolution fk = robot.end_point(e);
  const int aligned = robot.joint_jacobian(e, fk.point_m, j);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(fk.converged);
  EXPECT_EQ(aligned, -1);
}

}  // namespace
}  // namespace fsmc
