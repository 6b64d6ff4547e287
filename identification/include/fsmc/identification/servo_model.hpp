// The servo models a record can be fitted with, from the two-parameter K/(s(tau s + 1)) to the
// paper's third order, each with an optional input delay, input offset and dead zone.
//
//   G(s) = b0 / (s^n + a_{n-1} s^{n-1} + ... + a0),  n = 2 or 3,   y_angle = G(s) v(t - delay),
//   v = dz(u - offset),  dz(x) = sign(x) max(|x| - dead_zone, 0),
//
// with y the shaft angle; a speed record is the angle model's derivative, y_speed = s G(s) v, so
// one model serves both and the coefficients keep their meaning (a speed record of
// K/(s(tau s + 1)) is K/(tau s + 1)). The orders:
//   first  = integrator + first order, b0/(s^2 + a1 s): K = b0/a1 (rad/s per V), tau = 1/a1;
//   second = b0/(s^2 + a1 s + a0), a0 free: a position held by a spring or a closed loop;
//   third  = b0/(s^3 + a2 s^2 + a1 s + a0): the paper's servo (a0 zero or free).
// A lower-order model is lifted to third order (for the controllers, which are designed on a
// ThirdOrderPlant) by a fast real pole p: b0 p / ((s^2 + a1 s + a0)(s + p)), whose effect below
// p/10 is under 10 % in gain and 6 degrees in phase.
#pragma once

#include <array>
#include <complex>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "fsmc/core/plant.hpp"
#include "fsmc/core/sampled_record.hpp"  // OutputKind

namespace fsmc::identification {

enum class ModelOrder {
  first,   //!< integrator + first order K/(s(tau s + 1)) = b0/(s^2 + a1 s)
  second,  //!< b0/(s^2 + a1 s + a0), a0 free
  third,   //!< b0/(s^3 + a2 s^2 + a1 s + a0), the paper's servo
};
}  // namespace fsmc::identification

template <>
struct fsmc::EnumNames<fsmc::identification::ModelOrder> {
  using O = fsmc::identification::ModelOrder;
  static constexpr std::array<EnumWord<O>, 3> words{{{O::first, "first"}, {O::second, "second"}, {O::third, "third"}}};
};

namespace fsmc::identification {
//! The degree n of the denominator: 2 or 3.
[[nodiscard]] constexpr int degree_of(ModelOrder order) noexcept { return order == ModelOrder::third ? 3 : 2; }

struct ServoModel {
  ModelOrder order = ModelOrder::third;
  double a0 = 0.0;  //!< 1/s^n
  double a1 = 0.0;
  double a2 = 0.0;  //!< third order only (0 otherwise)
  double b0 = 1.0;
  double delay_s = 0.0;         //!< the plant sees u(t - delay_s), >= 0
  double input_offset_v = 0.0;  //!< v = dz(u - offset)
  double dead_zone_v = 0.0;     //!< half-width of the dead zone, >= 0

  [[nodiscard]] int degree() const noexcept { return degree_of(order); }
  //! The effective input v = dz(u - offset), V.
  [[nodiscard]] double effective_input(double u) const noexcept;
  //! Roots of the denominator (2 or 3), sorted by real part.
  [[nodiscard]] std::vector<std::complex<double>> poles() const;
  //! The third-order plant: exact for the third order, lifted by a real pole at `lift_pole_rad_s`
  //! otherwise (see the header's comment). Delay, offset and dead zone are not part of it.
  [[nodiscard]] ThirdOrderPlant third_order_plant(double lift_pole_rad_s) const;
  //! One line with every coefficient, enough to rebuild the model.
  [[nodiscard]] std::string to_string() const;
};

//! The pole that lifts a lower-order model to third order by default: 20 times its fastest pole
//! (rad/s), so that the lift changes nothing the record could have shown.
[[nodiscard]] double default_lift_pole_rad_s(const ServoModel& model);

//! The model of a ThirdOrderPlant: third order, no delay, offset or dead zone.
[[nodiscard]] ServoModel servo_model_of(const ThirdOrderPlant& plant);

//! The outputs of `model` at the times t for the inputs u (u_k held over [t_k, t_k+1)), from the
//! initial state x0 = (y, y', y'') of the angle at t_0 (SI; the plant at rest with no input
//! before t_0 when x0 = 0): the angle, or its derivative for OutputKind::speed. Exact for any
//! sampling times and any delay (record_simulator.hpp).
[[nodiscard]] std::vector<double> simulate_servo(const ServoModel& model, std::span<const double> t,
                                                 std::span<const double> u, OutputKind output = OutputKind::angle,
                                                 const Eigen::Vector3d& x0 = Eigen::Vector3d::Zero());

}  // namespace fsmc::identification
