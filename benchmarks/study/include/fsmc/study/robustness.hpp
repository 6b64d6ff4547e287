// The study's robustness set: the paper claims its law is "insensitive to parameter changes" and
// rejects disturbances strongly; these are the perturbations that test it, each a full scenario.
//   nominal         the paper case; the controllers use the identified model
//   model_+20/-20   the controllers' model off by +-20 %: a0, a1, a2 x (1 +- e) and b0 x (1 -+ e)
//   model_+40/-40   the same at +-40 %
//   disturbance_x2  every disturbance component doubled (the switching gains' D stays as designed)
//   actuator_limit  |u| <= 2 V, below the ~2.6 V the fastest leg needs: saturation happens
//   period_2ms      the control period doubled to 2 ms
//   position_only   the laws read an observer's estimate from an encoder angle (2^17 counts per
//                   motor revolution through the 40:1 gear: 1.2e-6 rad, plus 1e-6 rad of noise)
// The model is perturbed as tuning::perturbed_model does it, the denominator and b0 in opposite
// directions: scaling all four alike would leave the ratios a_i / b0 that u_eq uses unchanged.
#pragma once

#include <string>
#include <vector>

#include "fsmc/core/scenario.hpp"

namespace fsmc::study {

struct StudyCase {
  std::string name;
  std::string description;
  Scenario scenario;
};

//! The cases above, nominal first; `model` is what the controllers believe (the identified plant).
[[nodiscard]] std::vector<StudyCase> robustness_cases(const Scenario& nominal, const ThirdOrderPlant& model);

}  // namespace fsmc::study
