// When a fit that converged is a result (identify.hpp, fit_defect): one rule for every caller,
// the command line, the tuner's plant files and the Python module alike.
#include <cmath>
#include <string>

#include "fsmc/core/format_number.hpp"
#include "fsmc/identification/identify.hpp"

namespace fsmc::identification {

std::string fit_defect(const IdentificationResult& r) {
  for (const CoefficientEstimate& c : r.coefficients) {
    if (!std::isfinite(c.value)) return c.name + " is " + format_number(c.value);
    if (c.estimated && !std::isfinite(c.standard_error))
      return "the record does not determine " + c.name + " (its standard error is " + format_number(c.standard_error) +
             "); a record that excites the plant more, or a simpler structure, may";
  }
  const ThirdOrderPlant plant = r.plant();
  if (plant.b0 == 0.0) return "b0 = 0 (the input has no effect on the output)";
  // A solver that stops where its own estimate started it has found nothing; a user's guess
  // that is already the optimum is a result.
  const bool automatic_start = !r.options.initial_plant && !r.options.initial_model;
  const ThirdOrderPlant& start = r.start.plant;
  if (automatic_start && plant.a0 == start.a0 && plant.a1 == start.a1 && plant.a2 == start.a2 && plant.b0 == start.b0)
    return "the fit never left its automatic start (" + r.start.method + ")";
  for (const auto& [name, value] :
       {std::pair{"fit_percent", r.fit_percent}, {"residual_rms", r.residual_rms_rad}, {"noise_std", r.noise_std_rad}})
    if (!std::isfinite(value)) return std::string(name) + " is " + format_number(value) + " (check the units of y)";
  for (const double y : r.fitted_output)
    if (!std::isfinite(y)) return "the fitted output is not finite";
  return {};
}

}  // namespace fsmc::identification
