#include "fsmc/study/robustness.hpp"

#include <cmath>

#include "fsmc/tuning/cases.hpp"

namespace fsmc::study {

std::vector<StudyCase> robustness_cases(const Scenario& nominal, const ThirdOrderPlant& model) {
  Scenario base = nominal;
  base.controller_model = model;
  std::vector<StudyCase> cases;
  cases.push_back({"nominal", "the paper case, controllers on the identified model", base});
  for (double error : {0.2, -0.2, 0.4, -0.4}) {
    StudyCase c{.name = std::string("model_") + (error > 0 ? "+" : "-") + std::to_string(std::lround(100 * std::abs(error))),
                .description = "controllers' model off by " + std::to_string(std::lround(100 * error)) +
                               " % (a_i x (1 + e), b0 x (1 - e))",
                .scenario = base};
    c.scenario.controller_model = tuning::perturbed_model(model, error);
    cases.push_back(std::move(c));
  }
  StudyCase twice{.name = "disturbance_x2", .description = "every disturbance component doubled", .scenario = base};
  twice.scenario.disturbance = tuning::scaled_disturbance(base.disturbance, 2.0);
  cases.push_back(std::move(twice));
  StudyCase limit{.name = "actuator_limit", .description = "|u| <= 2 V", .scenario = base};
  limit.scenario.simulation.u_max_v = 2.0;
  cases.push_back(std::move(limit));
  StudyCase slow{.name = "period_2ms", .description = "control period 2 ms", .scenario = base};
  slow.scenario.simulation.sample_time_s = 2e-3;
  cases.push_back(std::move(slow));
  StudyCase sensed{.name = "position_only",
                   .description = "encoder angle only (1.2e-6 rad quantum, 1e-6 rad noise), observer estimates y', y''",
                   .scenario = base};
  sensed.scenario.simulation.sensing = PositionSensing{.quantisation_rad = 2.0 * 3.141592653589793 / 131072.0 / 40.0,
                                                       .noise_rad = 1e-6,
                                                       .seed = 11};
  cases.push_back(std::move(sensed));
  return cases;
}

}  // namespace fsmc::study
