// What the identification tests share: the paper's servo and a few records made from it.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "fsmc/core/plant.hpp"
#include "fsmc/core/sampled_record.hpp"
#include "fsmc/core/servo_motor.hpp"
#include "fsmc/identification/experiment_design.hpp"
#include "fsmc/identification/output_sensitivity.hpp"

namespace fsmc::test {

//! reduced_plant() of the paper's motor: b0 ~ 3007.48, a2 ~ 476.674, a1 ~ 121076, a0 = 0.
inline ThirdOrderPlant paper_plant() { return reduced_plant(ServoMotorParameters{}); }

//! (s + 1)(s^2 + 4 s + 13) with b0 = 2: a plant whose states are all of order one, a0 != 0.
inline const ThirdOrderPlant moderate_plant{.a0 = 13.0, .a1 = 17.0, .a2 = 5.0, .b0 = 2.0};

inline double relative_error(double value, double truth) { return std::abs(value / truth - 1.0); }

inline double peak(const std::vector<double>& y) {
  double p = 0.0;
  for (const double v : y) p = std::max(p, std::abs(v));
  return p;
}

//! The acceptance cases' unit step: 1 kHz over 1 s, the plant at rest for the first 10 ms.
inline identification::ExperimentPlan unit_step_plan(double noise_fraction_of_peak) {
  return {.input = {.kind = identification::InputKind::step, .amplitude = 1.0},
          .duration_s = 1.0,
          .sample_time_s = 1e-3,
          .rest_s = 0.01,
          .noise_fraction_of_peak = noise_fraction_of_peak};
}

//! The acceptance cases' PRBS: switching every 5 ms for 2 s at 1 kHz.
inline identification::ExperimentPlan prbs_plan(double noise_fraction_of_peak) {
  return {.input = {.kind = identification::InputKind::prbs, .amplitude = 1.0, .clock_period_s = 5e-3, .seed = 1},
          .duration_s = 2.0,
          .sample_time_s = 1e-3,
          .rest_s = 0.01,
          .noise_fraction_of_peak = noise_fraction_of_peak};
}

}  // namespace fsmc::test
