// The three-leg robot: inverse and forward kinematics agree, links keep their lengths, the
// Jacobian is the derivative, and unreachable points are refused with the leg named.
#include "fsmc/core/kinematics.hpp"

#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fsmc/core/errors.hpp"
#include "support/allocation_counter.hpp"

namespace fsmc {
namespace {

using ::testing::HasSubstr;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

//! Grid points of the paper's workspace (5 mm pitch) that every leg reaches with its links at
//! least ~17 degrees from aligned, and away from the forward singularity (the unit distal
//! directions span the plane well), where forward kinematics is well posed.
std::vector<Vec2> workspace_grid(const ParallelRobot& robot) {
  std::vector<Vec2> points;
  for (double x = 0.0; x <= 0.433 + 1e-9; x += 0.005) {
    for (double y = 0.0; y <= 0.5 + 1e-9; y += 0.005) {
      const Vec2 c{x, y};
      bool ok = true;
      for (int i = 0; i < 3 && ok; ++i) {
        const LegReach reach = robot.leg_reach(i, c);
        ok = reach.status == LegStatus::reachable && reach.sin_elbow > 0.3;
      }
      if (!ok) continue;
      Eigen::Matrix<double, 3, 2> normals;
      const Eigen::Vector3d theta = robot.inverse(c);
      for (int i = 0; i < 3; ++i) {
        normals.row(i) = (c - robot.elbow_point(i, theta[i])).normalized().transpose();
      }
      const double sigma_min =
          Eigen::JacobiSVD<Eigen::Matrix<double, 3, 2>>(normals).singularValues().minCoeff();
      if (sigma_min > 0.3) points.push_back(c);
    }
  }
  return points;
}

TEST(RobotGeometry, PaperHasThePapersBasesLinksAndElbows) {
  const RobotGeometry g = RobotGeometry::paper();
  EXPECT_EQ(g.legs[0].base_m, Vec2(0.0, 0.250));
  EXPECT_EQ(g.legs[1].base_m, Vec2(0.433, 0.0));
  EXPECT_EQ(g.legs[2].base_m, Vec2(0.433, 0.500));
  for (const LegGeometry& leg : g.legs) {
    EXPECT_EQ(leg.proximal_m, 0.244);
    EXPECT_EQ(leg.distal_m, 0.244);
    EXPECT_EQ(leg.elbow, +1);
  }
  EXPECT_NO_THROW(validate(g));
}

TEST(RobotGeometry, ValidateNamesTheLegAndTheField) {
  auto expect_message = [](RobotGeometry g, const char* message) {
    try {
      validate(g);
      ADD_FAILURE() << "no InputError for " << message;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(message));
    }
    EXPECT_THROW(ParallelRobot{g}, InputError);
  };
  RobotGeometry g = RobotGeometry::paper();
  g.legs[1].distal_m = -0.1;
  expect_message(g, "leg 2: distal_m must be positive and finite (got -0.1)");
  g = RobotGeometry::paper();
  g.legs[0].proximal_m = 0.0;
  expect_message(g, "leg 1: proximal_m must be positive and finite (got 0)");
  g = RobotGeometry::paper();
  g.legs[2].proximal_m = INFINITY;
  expect_message(g, "leg 3: proximal_m must be positive and finite");
  g = RobotGeometry::paper();
  g.legs[2].elbow = 0;
  expect_message(g, "leg 3: elbow must be +1 or -1 (got 0)");
  g = RobotGeometry::paper();
  g.legs[0].base_m.y() = NAN;
  expect_message(g, "leg 1: base_m must be finite");
}

TEST(ParallelRobot, RejectsASingularityToleranceOutsideZeroOne) {
  EXPECT_THROW(ParallelRobot(RobotGeometry::paper(), 0.0), InputError);
  EXPECT_THROW(ParallelRobot(RobotGeometry::paper(), 1.0), InputError);
  EXPECT_THROW(ParallelRobot(RobotGeometry::paper(), NAN), InputError);
  EXPECT_EQ(ParallelRobot(RobotGeometry::paper(), 0.01).singularity_tolerance(), 0.01);
}

TEST(ParallelRobot, WorkspaceGridIsLargeEnoughToMeanSomething) {
  // Guards the round-trip tests below against an empty or tiny grid.
  EXPECT_GT(workspace_grid(ParallelRobot(RobotGeometry::paper())).size(), 4000u);
}

TEST(ParallelRobot, InverseThenForwardRoundTripsOverTheWorkspace) {
  const ParallelRobot robot(RobotGeometry::paper());
  for (const Vec2& c : workspace_grid(robot)) {
    const Eigen::Vector3d theta = robot.inverse(c);
    const ForwardSolution fk = robot.forward(theta, c + Vec2(0.003, -0.002));
    EXPECT_TRUE(fk.converged) << c.transpose();
    EXPECT_LT((fk.point_m - c).norm(), 1e-9) << c.transpose();
    EXPECT_LT(fk.residual_m, 1e-12) << c.transpose();
    EXPECT_LE(fk.iterations, 6) << c.transpose();
  }
}

TEST(ParallelRobot, ForwardThenInverseRoundTripsOverTheWorkspace) {
  const ParallelRobot robot(RobotGeometry::paper());
  for (const Vec2& c : workspace_grid(robot)) {
    const Eigen::Vector3d theta = robot.inverse(c);
    const ForwardSolution fk = robot.forward(theta, c + Vec2(-0.002, 0.004));
    EXPECT_LT((robot.inverse(fk.point_m) - theta).cwiseAbs().maxCoeff(), 1e-9) << c.transpose();
  }
}

TEST(ParallelRobot, EveryLinkKeepsItsLengthAndTheElbowItsSide) {
  RobotGeometry g = RobotGeometry::paper();
  g.legs[1].elbow = -1;  // both branches
  const ParallelRobot robot(g);
  for (const Vec2& c : workspace_grid(robot)) {
    for (int i = 0; i < 3; ++i) {
      const LegGeometry& leg = g.legs[static_cast<std::size_t>(i)];
      const Vec2 b = robot.elbow_point(i, robot.inverse_leg(i, c));
      EXPECT_NEAR((b - leg.base_m).norm(), leg.proximal_m, 1e-15);
      EXPECT_NEAR((c - b).norm(), leg.distal_m, 1e-12);
      // elbow +1: B_i counter-clockwise of A_i C.
      EXPECT_GT(leg.elbow * cross(c - leg.base_m, b - leg.base_m), 0.0);
    }
  }
}

TEST(ParallelRobot, ElbowBranchesAreMirrorImagesAboutTheLineToThePoint) {
  RobotGeometry flipped = RobotGeometry::paper();
  for (LegGeometry& leg : flipped.legs) leg.elbow = -1;
  const ParallelRobot up(RobotGeometry::paper());
  const ParallelRobot down(flipped);
  const Vec2 c{0.27, 0.29};
  for (int i = 0; i < 3; ++i) {
    const Vec2 d = c - RobotGeometry::paper().legs[static_cast<std::size_t>(i)].base_m;
    EXPECT_NEAR(up.inverse_leg(i, c) + down.inverse_leg(i, c), 2.0 * std::atan2(d.y(), d.x()),
                1e-15);
  }
}

TEST(ParallelRobot, JointJacobianMatchesCentralFiniteDifferences) {
  const ParallelRobot robot(RobotGeometry::paper());
  const double h = 1e-5;
  for (const Vec2& c : {Vec2(0.25, 0.25), Vec2(0.30, 0.30), Vec2(0.20, 0.15), Vec2(0.35, 0.32)}) {
    const Eigen::Matrix<double, 3, 2> jacobian = robot.joint_jacobian(c);
    for (int j = 0; j < 2; ++j) {
      const Vec2 e = h * Vec2::Unit(j);
      // Fourth-order central difference: truncation ~h^4, rounding ~1e-16 / h.
      const Eigen::Vector3d fd = (-robot.inverse(c + 2 * e) + 8 * robot.inverse(c + e) -
                                  8 * robot.inverse(c - e) + robot.inverse(c - 2 * e)) /
                                 (12 * h);
      EXPECT_LT((jacobian.col(j) - fd).cwiseAbs().maxCoeff(), 1e-9) << c.transpose();
    }
  }
}

TEST(ParallelRobot, SeriesInverseGivesTheChainRuleDerivatives) {
  // Along C(t) = c0 + v t: theta = inverse(C), theta' = J(C) v, and the series' value is the
  // scalar inverse.
  const ParallelRobot robot(RobotGeometry::paper());
  const Vec2 c0{0.26, 0.28};
  const Vec2 v{0.03, -0.02};
  const auto t = Taylor<3>::variable(0.0);
  const Eigen::Matrix<double, 3, 2> jacobian = robot.joint_jacobian(c0);
  for (int i = 0; i < 3; ++i) {
    const Taylor<3> theta = robot.inverse_leg(i, c0.x() + v.x() * t, c0.y() + v.y() * t);
    EXPECT_EQ(theta.value(), robot.inverse_leg(i, c0));
    EXPECT_NEAR(theta.derivative(1), jacobian.row(i).dot(v), 1e-14);
  }
}

TEST(ParallelRobot, ForwardFitsInconsistentAnglesInTheLeastSquaresSense) {
  const ParallelRobot robot(RobotGeometry::paper());
  const Vec2 c{0.28, 0.26};
  Eigen::Vector3d theta = robot.inverse(c);
  theta[1] += 0.01;
  const ForwardSolution fk = robot.forward(theta, c);
  EXPECT_TRUE(fk.converged);
  // At the least-squares point the gradient sum_i n_i f_i vanishes and the reported residual is
  // the rms misfit there.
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
  EXPECT_GT(fk.residual_m, 1e-4);  // 0.01 rad on a 244 mm link moves B_2 by 2.4 mm
}

TEST(ParallelRobot, ForwardAndInverseAllocateNothing) {
  const ParallelRobot robot(RobotGeometry::paper());
  const Vec2 c{0.27, 0.27};
  Eigen::Vector3d theta;
  ForwardSolution fk;
  Eigen::Matrix<double, 3, 2> jacobian;
  const test::AllocationCounter counter;
  theta = robot.inverse(c);
  fk = robot.forward(theta, c + Vec2(0.001, 0.001));
  jacobian = robot.joint_jacobian(c);
  const LegReach reach = robot.leg_reach(0, c);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_LT((fk.point_m - c).norm(), 1e-9);
  EXPECT_TRUE(jacobian.allFinite());
  EXPECT_EQ(reach.status, LegStatus::reachable);
}

TEST(ParallelRobot, ForwardSaysWhenItCannotConverge) {
  const ParallelRobot robot(RobotGeometry::paper());
  const Vec2 c{0.27, 0.27};
  const Eigen::Vector3d theta = robot.inverse(c);
  // A guess on an elbow leaves that circle's normal undefined: no step is taken.
  const ForwardSolution on_elbow = robot.forward(theta, robot.elbow_point(0, theta[0]));
  EXPECT_FALSE(on_elbow.converged);
  EXPECT_EQ(on_elbow.iterations, 0);
  EXPECT_GT(on_elbow.residual_m, 0.1);
  const ForwardSolution good = robot.forward(theta, c + Vec2(0.001, 0.0));
  EXPECT_TRUE(good.converged);
  EXPECT_LE(good.iterations, 4);  // the simulator's case: a guess within a millimetre
}

TEST(ParallelRobot, ForwardRejectsNonFiniteInput) {
  const ParallelRobot robot(RobotGeometry::paper());
  EXPECT_THROW((void)robot.forward(Eigen::Vector3d(0.0, NAN, 0.0), Vec2(0.25, 0.25)), InputError);
  EXPECT_THROW((void)robot.forward(Eigen::Vector3d::Zero(), Vec2(INFINITY, 0.25)), InputError);
}

TEST(ParallelRobot, PointBeyondReachThrowsNamingTheLegAndTheDistance) {
  const ParallelRobot robot(RobotGeometry::paper());
  const Vec2 c{0.433, 0.4901};  // 490.1 mm above A2
  EXPECT_EQ(robot.leg_reach(1, c).status, LegStatus::beyond_reach);
  try {
    (void)robot.inverse_leg(1, c);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "leg 2: point (433.0, 490.1) mm is 490.1 mm from A2, beyond its reach 488.0 mm");
  }
}

TEST(ParallelRobot, PointInsideTheMinimumReachThrowsNamingTheLeg) {
  RobotGeometry g = RobotGeometry::paper();
  g.legs[0].proximal_m = 0.3;
  g.legs[0].distal_m = 0.2;  // reaches 100..500 mm from A1
  const ParallelRobot robot(g);
  const Vec2 c{0.05, 0.25};
  EXPECT_EQ(robot.leg_reach(0, c).status, LegStatus::too_close);
  try {
    (void)robot.inverse(c);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "leg 1: point (50.0, 250.0) mm is 50.0 mm from A1, inside its "
                 "minimum reach 100.0 mm");
  }
  EXPECT_NO_THROW((void)robot.inverse_leg(0, Vec2(0.11, 0.25)));
}

TEST(ParallelRobot, NearSingularPointsThrowNamingTheLeg) {
  const ParallelRobot robot(RobotGeometry::paper());
  const Vec2 a3 = RobotGeometry::paper().legs[2].base_m;
  const Vec2 direction = Vec2(-1.0, -1.0).normalized();
  // Stretched: 1e-8 m short of full reach the elbow angle is ~0.4 mrad from pi.
  const Vec2 stretched = a3 + (0.488 - 1e-8) * direction;
  EXPECT_EQ(robot.leg_reach(2, stretched).status, LegStatus::near_singular);
  EXPECT_LT(robot.leg_reach(2, stretched).sin_elbow, 1e-3);
  EXPECT_THROW((void)robot.inverse_leg(2, stretched), InputError);
  try {
    (void)robot.inverse_leg(2, stretched);
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("leg 3: point"));
    EXPECT_THAT(e.what(), HasSubstr("too near a singularity"));
  }
  // Exactly at full reach and, with equal links, folded onto the base.
  EXPECT_EQ(robot.leg_reach(2, a3 + 0.488 * direction).status, LegStatus::near_singular);
  EXPECT_EQ(robot.leg_reach(0, RobotGeometry::paper().legs[0].base_m).status,
            LegStatus::near_singular);
  try {
    (void)robot.inverse(RobotGeometry::paper().legs[0].base_m);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("leg 1: point (0.0, 250.0) mm is 0.0 mm from A1, too near a "
                                    "singularity"));
  }
  // 1e-6 m short the elbow is ~4 mrad from pi: inside the tolerance band no more.
  const Vec2 almost = a3 + (0.488 - 1e-6) * direction;
  EXPECT_GT(robot.leg_reach(2, almost).sin_elbow, 1e-3);
  EXPECT_NO_THROW((void)robot.inverse_leg(2, almost));
}

TEST(ParallelRobot, SinElbowIsTheSineOfTheAngleBetweenTheLinks) {
  const ParallelRobot robot(RobotGeometry::paper());
  const Vec2 c{0.29, 0.22};
  for (int i = 0; i < 3; ++i) {
    const Vec2 b = robot.elbow_point(i, robot.inverse_leg(i, c));
    const Vec2 a = RobotGeometry::paper().legs[static_cast<std::size_t>(i)].base_m;
    const double expected = std::abs(cross(a - b, c - b)) / (0.244 * 0.244);
    EXPECT_NEAR(robot.leg_reach(i, c).sin_elbow, expected, 1e-13);
  }
}

TEST(ParallelRobot, NonFinitePointAndBadLegIndexAreRefused) {
  const ParallelRobot robot(RobotGeometry::paper());
  EXPECT_EQ(robot.leg_reach(0, Vec2(NAN, 0.25)).status, LegStatus::not_finite);
  try {
    (void)robot.inverse_leg(0, Vec2(NAN, 0.25));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("leg 1: point (nan, 250.0) mm is not finite"));
  }
  EXPECT_THROW((void)robot.inverse_leg(3, Vec2(0.25, 0.25)), InputError);
  EXPECT_THROW((void)robot.inverse_leg(-1, Vec2(0.25, 0.25)), InputError);
  EXPECT_THROW((void)robot.elbow_point(3, 0.0), InputError);
}

TEST(ParallelRobot, PaperElbowsKeepThePaperMotionFarthestFromTheForwardSingularity) {
  // Forward kinematics is well posed where the unit distal directions n_i span the plane; its
  // distance from the forward singularity is the smallest singular value of [n_1; n_2; n_3].
  // Of the 8 branch sets the paper default maximises its minimum over the paper's path.
  auto worst_conditioning = [](const RobotGeometry& g) {
    const ParallelRobot robot(g);
    double worst = INFINITY;
    for (int k = 0; k <= 100; ++k) {
      const Vec2 c = Vec2(0.25, 0.25) + (k / 100.0) * Vec2(0.05, 0.05);
      const Eigen::Vector3d theta = robot.inverse(c);
      Eigen::Matrix<double, 3, 2> normals;
      for (int i = 0; i < 3; ++i) {
        normals.row(i) = (c - robot.elbow_point(i, theta[i])).normalized().transpose();
        EXPECT_GT(robot.leg_reach(i, c).sin_elbow, 0.85);  // every branch: far from aligned
      }
      worst = std::min(
          worst,
          Eigen::JacobiSVD<Eigen::Matrix<double, 3, 2>>(normals).singularValues().minCoeff());
    }
    return worst;
  };
  const double paper = worst_conditioning(RobotGeometry::paper());
  EXPECT_GT(paper, 1.0);  // sqrt(3/2) = 1.22 when the three directions are 120 deg apart
  for (int mask = 0; mask < 8; ++mask) {
    RobotGeometry g = RobotGeometry::paper();
    for (int i = 0; i < 3; ++i)
      g.legs[static_cast<std::size_t>(i)].elbow = (mask >> i) & 1 ? -1 : 1;
    EXPECT_LE(worst_conditioning(g), paper) << "elbow mask " << mask;
  }
}

}  // namespace
}  // namespace fsmc
