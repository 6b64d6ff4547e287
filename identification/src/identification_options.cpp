// The identification's options and their check, and what a coefficient's error means
// (identify.hpp); the fit itself is identify.cpp's.
#include <cmath>
#include <limits>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/validation.hpp"
#include "fsmc/identification/identify.hpp"

namespace fsmc::identification {

ModelStructure IdentificationOptions::structure() const {
  return {.a0 = a0,
          .estimate_initial_state = estimate_initial_state,
          .order = order,
          .output = output,
          .estimate_input_offset = estimate_input_offset,
          .estimate_dead_zone = estimate_dead_zone};
}

void validate(const IdentificationOptions& o, const std::string& field, FieldNames names) {
  const std::string at = field + ".";
  validate_options(o, identification_option_fields, names, field);
  if (o.estimate_delay && o.max_delay_samples > 1000)
    fsmc::reject(at + "max_delay_samples", "<= 1000", static_cast<double>(o.max_delay_samples));
  if (o.initial_model) {
    const ServoModel& m = *o.initial_model;
    if (m.order != o.order || !(m.a1 > 0.0) || (m.degree() == 3 && !(m.a2 > 0.0)) || !std::isfinite(m.b0) ||
        m.b0 == 0.0 || !std::isfinite(m.a0) || !std::isfinite(m.a1) || !std::isfinite(m.a2))
      throw InputError(at + "initial_model needs the options' order, a1 (and a2) finite and > 0, b0 finite and non-zero, got " +
                       m.to_string());
  }
  if (o.initial_plant) {
    const ThirdOrderPlant& p = *o.initial_plant;
    if (!std::isfinite(p.a0) || !std::isfinite(p.b0) || p.b0 == 0.0 || !(p.a1 > 0.0) || !(p.a2 > 0.0) ||
        !std::isfinite(p.a1) || !std::isfinite(p.a2))
      throw InputError(at + "initial_plant needs a1, a2 finite and > 0, b0 finite and non-zero, got " + p.to_string());
  }
}

double CoefficientEstimate::relative_standard_error() const {
  if (standard_error == 0.0) return 0.0;
  if (value == 0.0) return std::numeric_limits<double>::infinity();
  return standard_error / std::abs(value);
}

}  // namespace fsmc::identification
