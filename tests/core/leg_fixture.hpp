// Shared by the closed-loop tests: a single leg of the paper's servo tracking a sinusoid whose
// derivatives are exact, so that the tests exercise the control laws without the robot.
#pragma once

#include <cmath>
#include <vector>

#include "fsmc/core/servo_motor.hpp"
#include "fsmc/core/trajectory.hpp"

namespace fsmc::test {

inline ThirdOrderPlant paper_plant() { return reduced_plant(ServoMotorParameters{}); }

//! y_d = amplitude sin(omega t), sampled at k h for k = 0..round(duration/h).
inline std::vector<JointReference> sinusoid_reference(double amplitude, double omega, double duration_s,
                                                      double sample_time_s) {
  const auto n = static_cast<std::size_t>(std::llround(duration_s / sample_time_s));
  std::vector<JointReference> reference(n + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * sample_time_s;
    const double s = std::sin(omega * t);
    const double c = std::cos(omega * t);
    reference[k] = {.position = amplitude * s,
                    .velocity = amplitude * omega * c,
                    .acceleration = -amplitude * omega * omega * s,
                    .jerk = -amplitude * omega * omega * omega * c};
  }
  return reference;
}

}  // namespace fsmc::test
