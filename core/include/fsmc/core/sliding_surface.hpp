// The sliding surface of the paper, S = e'' + c1 e' + c0 e, with e = y - y_d (rad).
//
// On S = 0 the error obeys e'' + c1 e' + c0 e = 0, which decays for every initial condition exactly
// when s^2 + c1 s + c0 is Hurwitz, i.e. c0 > 0 and c1 > 0 (the paper's "roots in the negative
// half-plane"). S has the units of e'' (rad/s^2); c1 is in 1/s and c0 in 1/s^2.
#pragma once

#include <string>

namespace fsmc {

//! The tracking error and its first two derivatives: e, e', e'' (rad, rad/s, rad/s^2).
struct TrackingError {
  double position = 0.0;
  double velocity = 0.0;
  double acceleration = 0.0;
};

struct SlidingSurface {
  double c0 = 10000.0;  //!< 1/s^2; with c1 = 200 a double root at -100 rad/s
  double c1 = 200.0;    //!< 1/s

  //! \f$ S = \ddot e + c_1 \dot e + c_0 e \f$
  [[nodiscard]] double operator()(const TrackingError& e) const noexcept {
    return e.acceleration + c1 * e.velocity + c0 * e.position;
  }
};

//! Throws InputError unless c0 and c1 are finite and positive; `field` names them in the message.
void validate(const SlidingSurface& surface, const std::string& field = "surface");

}  // namespace fsmc
