#include "fsmc/core/kinematics.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

#include <Eigen/Dense>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/printf_string.hpp"

namespace fsmc {
namespace {

constexpr int leg_count = 3;
// Gauss-Newton stops once a step moves C by less than this: far below any mechanical tolerance,
// still above the rounding noise of |C - B_i| (~1e-17 m).
constexpr double forward_step_tolerance_m = 1e-12;
// Enough for a linearly converging fit of inconsistent angles; a good guess needs 3 or 4.
constexpr int forward_max_iterations = 30;

std::string leg_prefix(int leg) { return "leg " + std::to_string(leg + 1) + ": "; }

void require_positive_finite(double value, int leg, const char* field) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InputError(leg_prefix(leg) + field + " must be positive and finite (got " +
                     printf_string("%g", value) + ")");
  }
}

}  // namespace

RobotGeometry RobotGeometry::paper() {
  // All elbows +1 (B_i counter-clockwise of A_i C): of the 8 branch sets this keeps the paper's
  // motion (250, 250) -> (300, 300) mm farthest from the forward singularity (distal links
  // pairwise >= 38 deg apart); each leg's own singularity depends on |A_i C| only, not the branch.
  RobotGeometry g;
  g.legs[0] = {.base_m = Vec2{0.0, 0.250}, .proximal_m = 0.244, .distal_m = 0.244, .elbow = +1};
  g.legs[1] = {.base_m = Vec2{0.433, 0.0}, .proximal_m = 0.244, .distal_m = 0.244, .elbow = +1};
  g.legs[2] = {.base_m = Vec2{0.433, 0.500}, .proximal_m = 0.244, .distal_m = 0.244, .elbow = +1};
  return g;
}

void validate(const RobotGeometry& geometry) {
  for (int i = 0; i < leg_count; ++i) {
    const LegGeometry& leg = geometry.legs[static_cast<std::size_t>(i)];
    if (!leg.base_m.allFinite()) {
      throw InputError(leg_prefix(i) + "base_m must be finite (got (" +
                       printf_string("%g", leg.base_m.x()) + ", " + printf_string("%g", leg.base_m.y()) + "))");
    }
    require_positive_finite(leg.proximal_m, i, "proximal_m");
    require_positive_finite(leg.distal_m, i, "distal_m");
    if (leg.elbow != 1 && leg.elbow != -1) {
      throw InputError(leg_prefix(i) + "elbow must be +1 or -1 (got " + std::to_string(leg.elbow) +
                       ")");
    }
  }
}

ParallelRobot::ParallelRobot(RobotGeometry geometry, double singularity_tolerance)
    : geometry_(std::move(geometry)), singularity_tolerance_(singularity_tolerance) {
  validate(geometry_);
  if (!(singularity_tolerance_ > 0.0 && singularity_tolerance_ < 1.0)) {
    throw InputError("singularity_tolerance must be in (0, 1) (got " +
                     printf_string("%g", singularity_tolerance_) + ")");
  }
}

const LegGeometry& ParallelRobot::leg_geometry(int leg) const {
  if (leg < 0 || leg >= leg_count) {
    throw InputError("leg index " + std::to_string(leg) + " is outside 0..2");
  }
  return geometry_.legs[static_cast<std::size_t>(leg)];
}

LegReach ParallelRobot::leg_reach(int leg, const Vec2& c) const {
  const LegGeometry& g = leg_geometry(leg);
  const double p = g.proximal_m;
  const double l = g.distal_m;
  LegReach reach;
  reach.distance_m = (c - g.base_m).norm();
  reach.min_reach_m = std::abs(p - l);
  reach.max_reach_m = p + l;
  const double r = reach.distance_m;
  // Heron's formula in its factored form, accurate even for a flat triangle:
  // sin(gamma) = 2 area / (p l), 16 area^2 = (p+l+r)(l+r-p)(p+r-l)(p+l-r).
  const double area16 = (p + l + r) * (l + r - p) * (p + r - l) * (p + l - r);
  reach.sin_elbow = area16 > 0.0 ? std::sqrt(area16) / (2.0 * p * l) : 0.0;
  if (!c.allFinite()) {
    reach.status = LegStatus::not_finite;
  } else if (r > reach.max_reach_m) {
    reach.status = LegStatus::beyond_reach;
  } else if (r < reach.min_reach_m) {
    reach.status = LegStatus::too_close;
  } else if (reach.sin_elbow < singularity_tolerance_) {
    reach.status = LegStatus::near_singular;
  }
  return reach;
}

std::string ParallelRobot::describe(int leg, const Vec2& c, const LegReach& reach) const {
  const std::string point =
      "point (" + printf_string("%.1f", c.x() * 1e3) + ", " + printf_string("%.1f", c.y() * 1e3) + ") mm";
  const std::string from =
      " is " + printf_string("%.1f", reach.distance_m * 1e3) + " mm from A" + std::to_string(leg + 1);
  switch (reach.status) {
    case LegStatus::reachable:
      return {};
    case LegStatus::not_finite:
      return point + " is not finite";
    case LegStatus::beyond_reach:
      return point + from + ", beyond its reach " + printf_string("%.1f", reach.max_reach_m * 1e3) + " mm";
    case LegStatus::too_close:
      return point + from + ", inside its minimum reach " +
             printf_string("%.1f", reach.min_reach_m * 1e3) + " mm";
    case LegStatus::near_singular:
      return point + from + ", too near a singularity: |sin| of the elbow angle is " +
             printf_string("%.2g", reach.sin_elbow) + ", below " + printf_string("%g", singularity_tolerance_) +
             " (links nearly aligned)";
  }
  return {};
}

void ParallelRobot::require_reachable(int leg, const Vec2& c) const {
  const LegReach reach = leg_reach(leg, c);
  if (reach.status != LegStatus::reachable) {
    throw InputError(leg_prefix(leg) + describe(leg, c, reach));
  }
}

double ParallelRobot::inverse_leg(int leg, const Vec2& c) const {
  // The order-0 series is the plain value: one law for values and derivatives.
  return inverse_leg(leg, Taylor<0>::constant(c.x()), Taylor<0>::constant(c.y())).c[0];
}

Eigen::Vector3d ParallelRobot::inverse(const Vec2& c) const {
  return {inverse_leg(0, c), inverse_leg(1, c), inverse_leg(2, c)};
}

Vec2 ParallelRobot::elbow_point(int leg, double theta) const {
  const LegGeometry& g = leg_geometry(leg);
  return g.base_m + g.proximal_m * Vec2{std::cos(theta), std::sin(theta)};
}

ForwardSolution ParallelRobot::forward(const Eigen::Vector3d& theta, const Vec2& guess) const {
  if (!theta.allFinite() || !guess.allFinite()) {
    throw InputError("forward kinematics: theta and guess must be finite");
  }
  return fit_end_point(elbows(theta).point_m, guess);
}

ElbowPoints ParallelRobot::elbows(const Eigen::Vector3d& theta) const {
  if (!theta.allFinite()) throw InputError("forward kinematics: theta must be finite");
  ElbowPoints e;
  for (std::size_t i = 0; i < e.point_m.size(); ++i) {
    const LegGeometry& g = geometry_.legs[i];
    e.direction[i] = Vec2{std::cos(theta[static_cast<Eigen::Index>(i)]), std::sin(theta[static_cast<Eigen::Index>(i)])};
    e.point_m[i] = g.base_m + g.proximal_m * e.direction[i];
  }
  return e;
}

ForwardSolution ParallelRobot::end_point(const ElbowPoints& elbows) const {
  const std::array<Vec2, 3>& b = elbows.point_m;
  const double l1 = geometry_.legs[0].distal_m;
  const double l2 = geometry_.legs[1].distal_m;
  const double l3 = geometry_.legs[2].distal_m;
  // Relative to B_1, so that the right-hand sides are differences of small numbers, not of |B_i|^2.
  const Vec2 d2 = b[1] - b[0];
  const Vec2 d3 = b[2] - b[0];
  const double r2 = 0.5 * (d2.squaredNorm() + l1 * l1 - l2 * l2);
  const double r3 = 0.5 * (d3.squaredNorm() + l1 * l1 - l3 * l3);
  const double det = d2.x() * d3.y() - d2.y() * d3.x();
  // Collinear elbows leave the two lines parallel: no unique point (and no Jacobian either).
  if (!(std::abs(det) > 1e-12 * d2.squaredNorm() + 1e-12 * d3.squaredNorm())) {
    ForwardSolution none;
    none.point_m = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
    none.residual_m = std::numeric_limits<double>::quiet_NaN();
    return none;
  }
  const Vec2 x{(r2 * d3.y() - r3 * d2.y()) / det, (d2.x() * r3 - d3.x() * r2) / det};
  return fit_end_point(b, b[0] + x);
}

ForwardSolution ParallelRobot::fit_end_point(const std::array<Vec2, 3>& elbows, Vec2 c) const {
  std::array<double, 3> distal{};
  for (std::size_t i = 0; i < distal.size(); ++i) distal[i] = geometry_.legs[i].distal_m;

  ForwardSolution solution;
  while (solution.iterations < forward_max_iterations) {
    // Residual f_i = |C - B_i| - l_i, gradient row n_i = (C - B_i)^T / |C - B_i|;
    // step = -(sum n_i n_i^T)^-1 sum n_i f_i.
    Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
    Vec2 gradient = Vec2::Zero();
    bool degenerate = false;
    for (std::size_t i = 0; i < elbows.size(); ++i) {
      const Vec2 e = c - elbows[i];
      const double d = e.norm();
      if (d == 0.0) {
        degenerate = true;  // C on an elbow: the circle's normal is undefined
        break;
      }
      const Vec2 n = e / d;
      normal += n * n.transpose();
      gradient += n * (d - distal[i]);
    }
    const double det = normal.determinant();
    // The trace is 3 (unit normals); det -> 0 when all distal links are parallel.
    if (degenerate || !(det > 1e-12)) break;
    // The 2x2 normal equations by the adjugate: normal^-1 = adj(normal) / det.
    const Vec2 step{-(normal(1, 1) * gradient.x() - normal(0, 1) * gradient.y()) / det,
                    -(normal(0, 0) * gradient.y() - normal(1, 0) * gradient.x()) / det};
    c += step;
    ++solution.iterations;
    if (step.norm() <= forward_step_tolerance_m) {
      solution.converged = true;
      break;
    }
  }

  double sum_squares = 0.0;
  for (std::size_t i = 0; i < elbows.size(); ++i) {
    const double f = (c - elbows[i]).norm() - distal[i];
    sum_squares += f * f;
  }
  solution.point_m = c;
  solution.residual_m = std::sqrt(sum_squares / leg_count);
  return solution;
}

int ParallelRobot::joint_jacobian(const ElbowPoints& elbows, const Vec2& c,
                                  Eigen::Matrix<double, 3, 2>& jacobian) const {
  for (std::size_t i = 0; i < elbows.point_m.size(); ++i) {
    const Vec2 e = c - elbows.point_m[i];
    const Vec2& u = elbows.direction[i];
    // The same differentiation as below, at the actual angle: 2 e^T dC - 2 p (u x e) dtheta = 0.
    const double u_cross_e = u.x() * e.y() - u.y() * e.x();
    // |u x e| / |e| is |sin| of the angle at B_i between the links; compared squared, no root.
    if (!(u_cross_e * u_cross_e >= singularity_tolerance_ * singularity_tolerance_ * e.squaredNorm()))
      return static_cast<int>(i);
    jacobian.row(static_cast<Eigen::Index>(i)) = e.transpose() / (geometry_.legs[i].proximal_m * u_cross_e);
  }
  return -1;
}

Eigen::Matrix<double, 3, 2> ParallelRobot::joint_jacobian(const Vec2& c) const {
  Eigen::Matrix<double, 3, 2> jacobian;
  for (int i = 0; i < leg_count; ++i) {
    const double theta = inverse_leg(i, c);
    const Vec2 e = c - elbow_point(i, theta);
    const double p = geometry_.legs[static_cast<std::size_t>(i)].proximal_m;
    // d/dC of |C - B|^2 = l^2 with B = A + p u(theta): 2 e^T dC - 2 p (u x e) dtheta = 0.
    const double u_cross_e = std::cos(theta) * e.y() - std::sin(theta) * e.x();
    jacobian.row(i) = e.transpose() / (p * u_cross_e);
  }
  return jacobian;
}

}  // namespace fsmc
