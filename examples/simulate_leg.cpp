// One leg of the paper's servo under the fuzzy sliding-mode law (fsmc::core alone): it tracks a
// sinusoid against a disturbance, sampled at 1 kHz. Besides the largest tracking error the program
// prints what bounds it: the error is the sliding variable S = e'' + c1 e' + c0 e filtered by
// 1 / (s^2 + c1 s + c0); with the default c1^2 = 4 c0 (a double root) that filter's impulse
// response is positive and integrates to 1 / c0, so |e| <= max |S| / c0 from a start on the
// reference.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "fsmc/core/disturbance.hpp"
#include "fsmc/core/servo_motor.hpp"
#include "fsmc/core/simulation.hpp"
#include "fsmc/core/sliding_mode.hpp"

namespace {
double largest_magnitude(const std::vector<double>& values) {
  double m = 0.0;
  for (double v : values) m = std::max(m, std::abs(v));
  return m;
}
}  // namespace

int main() {
  const fsmc::ThirdOrderPlant plant = fsmc::reduced_plant(fsmc::ServoMotorParameters{});  // the paper's servo
  const fsmc::SimulationOptions options;                                                  // 1 kHz, |u| <= 10 V
  const double h = options.sample_time_s;

  // y_d = 0.05 sin(pi t / 2) rad for 4 s, with its derivatives up to the third (the law needs
  // y_d'''). Slow on purpose: this servo turns at 0.025 rad/s per V, so 0.08 rad/s takes 3 V.
  const double a = 0.05, w = std::numbers::pi / 2.0;
  std::vector<fsmc::JointReference> reference(4001);
  for (std::size_t k = 0; k < reference.size(); ++k) {
    const double t = static_cast<double>(k) * h, s = std::sin(w * t), c = std::cos(w * t);
    reference[k] = {.position = a * s, .velocity = a * w * c, .acceleration = -a * w * w * s,
                    .jerk = -a * w * w * w * c};
  }
  // A 1 Hz sinusoid and a load step at 2 s: |d| <= D = 1500 rad/s^3, about 0.5 V of command.
  const fsmc::Disturbance disturbance({fsmc::SinusoidDisturbance{.amplitude = 1000.0, .frequency_hz = 1.0},
                                       fsmc::StepDisturbance{.amplitude = 500.0, .time_s = 2.0}});

  const fsmc::FuzzySmcGains gains;             // the paper's surface (c0 = 1e4, c1 = 200) and scalings
  fsmc::FuzzySmc controller(plant, gains);     // its model of the plant is exact here
  fsmc::LegTrace trace;
  fsmc::simulate_leg(fsmc::DiscretePlant::discretise(plant, h), disturbance, controller, reference, options,
                     /*leg_number=*/0, trace);

  const double max_s = largest_magnitude(trace.surface);
  std::printf("samples = %zu\n", trace.error.size());
  std::printf("disturbance bound D = %g rad/s^3\n", disturbance.bound());
  std::printf("max |e| = %.6g rad\n", largest_magnitude(trace.error));
  std::printf("max |S| = %.6g rad/s^2\n", max_s);
  std::printf("max |S| / c0 = %.6g rad\n", max_s / gains.surface.c0);
  std::printf("peak |u| = %.6g V\n", largest_magnitude(trace.u));
}
