// Kinematics of the planar three-leg parallel robot of the paper (Fig. 1): leg i is a servo at
// the base A_i turning the proximal link A_i B_i (angle theta_i from +x); the distal link B_i C
// joins the end point C(X, Y) that the three legs share.
//
// Inverse kinematics, per leg, with d = C - A_i, r = |d|, proximal p, distal l:
//   phi = atan2(d_y, d_x),  cos(beta) = (p^2 + r^2 - l^2) / (2 p r),  theta = phi + elbow * beta,
// (law of cosines in the triangle A_i B_i C; elbow = +1 puts B_i counter-clockwise of the line
// A_i C). theta is not wrapped, so it is continuous in C except across the ray from A_i towards -x;
// for the paper's bases that ray lies outside the region all three legs reach.
// Forward kinematics: C is the point at distance l from the three elbows B_i(theta_i), the
// least-squares fit of the three circle equations (two would do; the third makes it a fit whose
// residual says how consistent the three angles are). end_point() needs no guess: subtracting
// leg 1's circle from the others' leaves two linear equations in C, exact where the legs meet,
// and Gauss-Newton from there reaches the least-squares point in a step or two. forward() runs the
// same Gauss-Newton from a caller's guess.
// A leg is singular where its links align (the elbow angle at B_i is 0 or pi): there theta is not
// a smooth function of C, and the derivatives the controller needs blow up.
//
// Units: m and rad throughout; error messages print mm, as the paper does.
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

#include "fsmc/core/taylor.hpp"

namespace fsmc {

using Vec2 = Eigen::Vector2d;

struct LegGeometry {
  Vec2 base_m{0.0, 0.0};      //!< A_i
  double proximal_m = 0.244;  //!< |A_i B_i|
  double distal_m = 0.244;    //!< |B_i C|
  int elbow = +1;             //!< +1: theta = phi + beta, -1: theta = phi - beta
};

struct RobotGeometry {
  std::array<LegGeometry, 3> legs{};

  //! A1(0, 250), A2(433, 0), A3(433, 500) mm, all links 244 mm, elbows (+1, +1, +1).
  [[nodiscard]] static RobotGeometry paper();
};

//! Throws InputError unless every link is positive and finite, every elbow is +-1 and every base
//! is finite; the message names the leg (1..3) and the field, e.g. "leg 2: distal_m must be ...".
void validate(const RobotGeometry& geometry);

//! Why a leg can or cannot reach a point.
enum class LegStatus {
  reachable,
  not_finite,     //!< the point has a NaN or infinite coordinate
  beyond_reach,   //!< r > p + l
  too_close,      //!< r < |p - l|
  near_singular,  //!< |sin| of the elbow angle below the robot's singularity tolerance
};

struct LegReach {
  LegStatus status = LegStatus::reachable;
  double distance_m = 0.0;   //!< r = |A_i C|
  double min_reach_m = 0.0;  //!< |p - l|
  double max_reach_m = 0.0;  //!< p + l
  double sin_elbow = 0.0;    //!< |sin| of the angle at B_i between the links (0: aligned)
};

//! What three joint angles fix before any end point is sought: the elbows B_i and the proximal
//! links' directions u_i = (cos theta_i, sin theta_i). One sine and cosine per leg, shared by the
//! end point and the joint Jacobian at these angles.
struct ElbowPoints {
  std::array<Vec2, 3> point_m;
  std::array<Vec2, 3> direction;
};

struct ForwardSolution {
  Vec2 point_m{0.0, 0.0};
  double residual_m = 0.0;  //!< rms over the legs of |B_i C| - l_i
  int iterations = 0;       //!< Gauss-Newton steps taken
  bool converged = false;   //!< false if the steps did not settle or the normals were parallel
};

class ParallelRobot {
public:
  //! Validates the geometry; singularity_tolerance must lie in (0, 1).
  explicit ParallelRobot(RobotGeometry geometry, double singularity_tolerance = 1e-3);

  [[nodiscard]] const RobotGeometry& geometry() const { return geometry_; }
  [[nodiscard]] double singularity_tolerance() const { return singularity_tolerance_; }

  //! Whether leg (0-based) can reach c, and why not; never throws for a valid leg index, never
  //! allocates.
  [[nodiscard]] LegReach leg_reach(int leg, const Vec2& c) const;
  //! One line for a failed LegReach, without the leg prefix: "point (250.0, 250.0) mm is 490.1 mm
  //! from A2, beyond its reach 488.0 mm"; empty when reachable.
  [[nodiscard]] std::string describe(int leg, const Vec2& c, const LegReach& reach) const;

  //! Joint angle of leg (0-based index) that puts the end point at c. Throws InputError
  //! "leg 2: point (x, y) mm is 490.1 mm from A2, beyond its reach 488.0 mm" (also for too close
  //! and near-singular points), the leg numbered 1..3 in the message.
  [[nodiscard]] double inverse_leg(int leg, const Vec2& c) const;
  //! The three joint angles for end point c.
  [[nodiscard]] Eigen::Vector3d inverse(const Vec2& c) const;
  //! The same law on series: theta(t0 + tau) from C(t0 + tau) = (x, y), derivatives exact.
  template <int N>
  [[nodiscard]] Taylor<N> inverse_leg(int leg, const Taylor<N>& x, const Taylor<N>& y) const;

  //! B_i = A_i + p (cos theta, sin theta).
  [[nodiscard]] Vec2 elbow_point(int leg, double theta) const;

  //! End point from the three joint angles: least-squares point at distance distal_m from each
  //! B_i, min sum_i (|C - B_i| - l_i)^2, by Gauss-Newton from `guess` (a few steps from a guess
  //! within millimetres). The three circles meet exactly when theta is consistent. Allocation-free.
  [[nodiscard]] ForwardSolution forward(const Eigen::Vector3d& theta, const Vec2& guess) const;

  //! B_i and u_i of the three joint angles (finite, else InputError). Allocation-free.
  [[nodiscard]] ElbowPoints elbows(const Eigen::Vector3d& theta) const;

  //! The least-squares end point of `elbows`, the point forward() converges to, without a guess:
  //! with D_i = B_i - B_1 and X = C - B_1, |X|^2 = l_1^2 and |X - D_i|^2 = l_i^2 give
  //! 2 D_i^T X = |D_i|^2 + l_1^2 - l_i^2 (i = 2, 3), then Gauss-Newton from that X. Not converged
  //! (and not finite) when the three elbows are collinear. Allocation-free.
  [[nodiscard]] ForwardSolution end_point(const ElbowPoints& elbows) const;

  //! d theta / d C at the angles of `elbows` and their end point c: row i = e_i^T / (p_i (u_i x e_i)),
  //! e_i = C - B_i, with no inverse kinematics re-solved. Returns the first leg (0-based) whose
  //! links are aligned at c within the singularity tolerance (|u_i x e_i| / |e_i|), where no
  //! Jacobian exists, or -1 when every row was filled. Allocation-free.
  [[nodiscard]] int joint_jacobian(const ElbowPoints& elbows, const Vec2& c,
                                   Eigen::Matrix<double, 3, 2>& jacobian) const;

  //! d theta / d C (3x2) at c: row i = (C - B_i)^T / (p_i (u_i x (C - B_i))),
  //! u_i = (cos theta_i, sin theta_i), from differentiating |C - B_i(theta_i)|^2 = l_i^2.
  [[nodiscard]] Eigen::Matrix<double, 3, 2> joint_jacobian(const Vec2& c) const;

private:
  //! Throws InputError for a bad leg index or an unreachable point (message with "leg n: ").
  void require_reachable(int leg, const Vec2& c) const;
  [[nodiscard]] const LegGeometry& leg_geometry(int leg) const;
  //! Gauss-Newton on the circles of `elbows` from c (the loop forward() and end_point() share).
  [[nodiscard]] ForwardSolution fit_end_point(const std::array<Vec2, 3>& elbows, Vec2 c) const;

  RobotGeometry geometry_;
  double singularity_tolerance_;
};

template <int N>
Taylor<N> ParallelRobot::inverse_leg(int leg, const Taylor<N>& x, const Taylor<N>& y) const {
  require_reachable(leg, Vec2{x.c[0], y.c[0]});
  const LegGeometry& g = leg_geometry(leg);
  const Taylor<N> dx = x - g.base_m.x();
  const Taylor<N> dy = y - g.base_m.y();
  const Taylor<N> r2 = dx * dx + dy * dy;
  const Taylor<N> r = sqrt(r2);
  const double p = g.proximal_m;
  const double l = g.distal_m;
  //! cos(beta) = (p^2 + r^2 - l^2) / (2 p r): law of cosines in A_i B_i C.
  const Taylor<N> cos_beta = (r2 + (p * p - l * l)) / (2.0 * p * r);
  return atan2(dy, dx) + static_cast<double>(g.elbow) * acos(cos_beta);
}

}  // namespace fsmc
