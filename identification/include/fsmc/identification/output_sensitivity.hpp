// The output of a candidate plant over a record, with its exact derivatives with respect to the
// coefficients and the initial state: what the output-error fit minimises, and what its Jacobian
// and the Fisher information are made of.
//
// The plant y''' + a2 y'' + a1 y' + a0 y = b0 u is discretised exactly for the zero-order-held u
// (x_k+1 = Phi x_k + Gamma u_k, y_k = x_k,1). Its derivatives follow from the sensitivity system
// (Van Loan's block-triangular exponential): with theta one of a0, a1, a2,
//   d/dt (dx/dtheta) = A dx/dtheta + (dA/dtheta) x,   dA/da_i = -e3 e_i^T,
// so the exponential of [[A, 0], [dA/dtheta, A]] (bordered by the input) holds e^{A h} and its exact
// derivative d e^{A h}/dtheta in its lower-left block. One 13x13 exponential gives all three; b0 and
// the initial state enter linearly and need none. Every derivative is then as exact as the
// simulation itself (~1e-14 relative), unlike finite differences (~1e-8 at best).
//
// Scaling, as in core's DiscretePlant: time in samples (sigma = t / h) and state z = (y, h y',
// h^2 y''), so that the exponent's entries a_i h^(3-i) are O(1) for any sensible h; b0 h^3 is
// taken out of the exponential altogether (the forcing column is e3), so a tiny b0 h^3 ~ 3e-6 loses
// no digits. Units at this interface are SI: rad, V, s and the coefficients' own units.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "fsmc/core/plant.hpp"

namespace fsmc::identification {

//! Columns of a sensitivity row: dy_k / d(a0, a1, a2, b0, y(0), y'(0), y''(0)).
inline constexpr std::size_t sensitivity_columns = 7;
enum SensitivityColumn : std::size_t { col_a0 = 0, col_a1, col_a2, col_b0, col_y0, col_dy0, col_ddy0 };

//! The zero-order-hold transition over tau time units of the scaled companion system of degree n
//! (2 or 3: z' = F z + e_n v, F's last row -alpha_0 .. -alpha_n-1, the rows below n zero), with
//! its derivatives with respect to alpha_i (i < n): the building block of every discretisation here
//! (one per distinct interval of a record, see record_simulator.hpp).
struct CompanionTransition {
  Eigen::Matrix3d phi = Eigen::Matrix3d::Identity();  //!< e^{F tau}
  Eigen::Vector3d gamma = Eigen::Vector3d::Zero();    //!< \f$ \int_0^\tau e^{F s} ds\, e_n \f$
  std::array<Eigen::Matrix3d, 3> dphi{};              //!< d phi / d alpha_i (zero unless asked for)
  std::array<Eigen::Vector3d, 3> dgamma{};            //!< d gamma / d alpha_i
};
//! Fills `out`; false when the exponential is not finite (an unstable candidate over a long
//! interval). Without derivatives only the 4x4 bordered exponential is computed. Allocation-free.
[[nodiscard]] bool companion_transition(int degree, const std::array<double, 3>& alpha, double tau,
                                        bool with_derivatives, CompanionTransition& out) noexcept;

//! The plant discretised for one sample time, in the scaled coordinates, with the derivatives of
//! the transition with respect to alpha_i = a_i h^(3-i).
struct SensitivityDiscretisation {
  double sample_time_s = 0.0;
  double beta = 0.0;                                      //!< b0 h^3
  Eigen::Matrix3d phi = Eigen::Matrix3d::Identity();      //!< e^F, F = companion(alpha)
  Eigen::Vector3d gamma = Eigen::Vector3d::Zero();        //!< \f$ \int_0^1 e^{F s} ds\, e_3 \f$
  std::array<Eigen::Matrix3d, 3> dphi{};                  //!< d phi / d alpha_i
  std::array<Eigen::Vector3d, 3> dgamma{};                //!< d gamma / d alpha_i

  //! Validates the plant and h (InputError); throws InputError when the exponential overflows.
  [[nodiscard]] static SensitivityDiscretisation discretise(const ThirdOrderPlant& plant, double sample_time_s);
};

//! Every sensitivity column, in order.
inline constexpr std::array<std::size_t, sensitivity_columns> all_sensitivity_columns = {
    col_a0, col_a1, col_a2, col_b0, col_y0, col_dy0, col_ddy0};

//! Simulates n = y.size() samples: y_0 = x0(0), then x_k+1 from x_k and the input u_{k - delay}
//! (0 before the record: the plant is taken at rest with no input before t_0). u needs at least
//! n - 1 values. With a non-empty `jacobian`, also writes dy_k/dtheta in SI for the sensitivity
//! `columns` asked (each SensitivityColumn at most once), row-major: n rows of columns.size()
//! values, so that a solver's Jacobian can be filled in place. Allocation-free: the hot loop of
//! the fit; the derivatives nobody asked for are not propagated.
void simulate_output(const SensitivityDiscretisation& model, std::span<const double> u, const Eigen::Vector3d& x0,
                     std::size_t delay_samples, std::span<double> y, std::span<double> jacobian = {},
                     std::span<const std::size_t> columns = all_sensitivity_columns);

//! Convenience: the n = u.size() outputs of `plant` sampled at h.
[[nodiscard]] std::vector<double> simulate_output(const ThirdOrderPlant& plant, double sample_time_s,
                                                  std::span<const double> u,
                                                  const Eigen::Vector3d& x0 = Eigen::Vector3d::Zero(),
                                                  std::size_t delay_samples = 0);

}  // namespace fsmc::identification
