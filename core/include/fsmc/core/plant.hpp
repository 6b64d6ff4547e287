// The servo of one leg as the paper models it: a third-order linear plant, eq. (1)-(2),
//   y''' + a2 y'' + a1 y' + a0 y = b0 u + d(t),   G(s) = b0 / (s^3 + a2 s^2 + a1 s + a0),
// with y the joint (output-shaft) angle in rad, u the command in V and d the equivalent disturbance
// in rad/s^3. The state is x = [y, y', y''] (rad, rad/s, rad/s^2), in companion form.
//
// DiscretePlant is its exact zero-order-hold discretisation for a sample time h: u is held over the
// sample and d is taken as the quadratic through its values at t, t + h/2 and t + h, both integrated
// exactly through the matrix exponential of the plant augmented with the disturbance's integrator chain.
#pragma once

#include <Eigen/Core>
#include <array>
#include <complex>
#include <cstddef>
#include <string>
#include <vector>

namespace fsmc {

struct ThirdOrderPlant {
  double a0 = 0.0;  //!< 1/s^3; 0 when y is the shaft angle (the servo integrates speed)
  double a1 = 0.0;  //!< 1/s^2
  double a2 = 0.0;  //!< 1/s
  double b0 = 1.0;  //!< rad/(s^3 V), the high-frequency gain: 1 V of u is worth b0 of y'''

  //! \f$ A = \begin{bmatrix} 0&1&0\\ 0&0&1\\ -a_0&-a_1&-a_2 \end{bmatrix} \f$, so \f$ \dot x = A x + B u +
  //! e_3 d \f$.
  [[nodiscard]] Eigen::Matrix3d state_matrix() const;
  //! \f$ B = (0, 0, b_0)^T \f$.
  [[nodiscard]] Eigen::Vector3d input_vector() const;
  //! Roots of \f$ s^3 + a_2 s^2 + a_1 s + a_0 \f$, sorted by real part, then imaginary part.
  [[nodiscard]] std::array<std::complex<double>, 3> poles() const;
  //! \f$ G(0) = b_0 / a_0 \f$; +inf (signed like b0) when a0 == 0, the integrating servo.
  [[nodiscard]] double dc_gain() const;
  //! One line with every coefficient to full precision, enough to rebuild the plant from a report.
  [[nodiscard]] std::string to_string() const;
};

//! Throws InputError naming `field`.a0 ... `field`.b0 unless every coefficient is finite and b0 != 0.
void validate(const ThirdOrderPlant& plant, const std::string& field = "plant");

//! Exact zero-order-hold discretisation for sample time h, from the matrix exponential of the
//! augmented system (Eigen unsupported MatrixFunctions). The disturbance may vary within a sample: it
//! enters through its values at t, t+h/2 and t+h, integrated exactly as the quadratic through them
//! (the state is augmented with a chain of integrators carrying d, d', d''/2), so the step is exact
//! for any d that is quadratic within a sample, constant d included, and fourth-order accurate in h
//! for a smooth d.
struct DiscretePlant {
  ThirdOrderPlant continuous;                         //!< the plant this discretises
  double sample_time_s = 0.0;                         //!< h, s
  Eigen::Matrix3d phi = Eigen::Matrix3d::Identity();  //!< \f$ e^{A h} \f$
  Eigen::Vector3d gamma_u = Eigen::Vector3d::Zero();  //!< \f$ \int_0^h e^{A\tau} d\tau\, B \f$
  //! Weights of d(t), d(t+h/2), d(t+h): the quadratic's integral through \f$ e^{A(h-\tau)} e_3 \f$.
  std::array<Eigen::Vector3d, 3> gamma_d = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                            Eigen::Vector3d::Zero()};

  //! Validates the plant and h (finite, > 0); throws InputError when \f$ e^{A h} \f$ overflows.
  [[nodiscard]] static DiscretePlant discretise(const ThirdOrderPlant& plant, double sample_time_s);

  //! x(t+h) = phi x + gamma_u u + gamma_d[0] d(t) + gamma_d[1] d(t+h/2) + gamma_d[2] d(t+h).
  //! Allocation-free. Always inlined (as the two calls that feed it, reduced_step() and
  //! DisturbanceSamples::input()): the leg loop's state goes through the three every sample,
  //! and a call passes it through memory on the loop's critical path.
  [[nodiscard, gnu::always_inline]] Eigen::Vector3d step(const Eigen::Vector3d& x, double u, double d_start,
                                                         double d_mid, double d_end) const noexcept {
    return phi * x + gamma_u * u + gamma_d[0] * d_start + gamma_d[1] * d_mid + gamma_d[2] * d_end;
  }
};

//! Output samples y(k h), k = 0..n (n + 1 values), for a step of `amplitude` V in u at t = 0 from
//! rest, with d = 0.
[[nodiscard]] std::vector<double> step_response(const ThirdOrderPlant& plant, double sample_time_s,
                                                std::size_t n, double amplitude = 1.0);

}  // namespace fsmc
