#include "fsmc/tuning/cases.hpp"

#include <cmath>
#include <variant>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc::tuning {

ThirdOrderPlant perturbed_model(const ThirdOrderPlant& model, double error) {
  if (!(std::abs(error) < 1.0)) reject("the model error", "within (-1, 1)", error);
  return {.a0 = model.a0 * (1.0 + error),
          .a1 = model.a1 * (1.0 + error),
          .a2 = model.a2 * (1.0 + error),
          .b0 = model.b0 * (1.0 - error)};
}

void validate(const MeasurementNoise& noise, const std::string& field) {
  validate_options(noise, measurement_noise_fields, FieldNames::member, field);
}

void validate(const RobustSetOptions& options, const std::string& field) {
  validate_options(options, robust_set_option_fields, FieldNames::member, field);
  if (options.model_error >= 1.0) reject(field + ".model_error", "< 1 (b0 would change sign)", options.model_error);
  if (options.disturbance_factor < 1.0) reject(field + ".disturbance_factor", "finite and >= 1", options.disturbance_factor);
  validate(options.noise, field + ".noise");
}

std::string robust_set_text(const RobustSetOptions& options) {
  return "nominal, model +-" + format_number(100.0 * options.model_error) + " %, disturbance x" +
         format_number(options.disturbance_factor) + ", sensor noise";
}

Disturbance scaled_disturbance(const Disturbance& disturbance, double factor) {
  std::vector<DisturbanceComponent> components = disturbance.components();
  for (DisturbanceComponent& c : components) {
    std::visit(
        [factor](auto& component) {
          using T = std::decay_t<decltype(component)>;
          if constexpr (std::is_same_v<T, ConstantDisturbance>)
            component.value *= factor;
          else
            component.amplitude *= factor;
        },
        c);
  }
  return Disturbance(std::move(components));
}

std::vector<TuningCase> robust_cases(const Scenario& nominal, const RobustSetOptions& options) {
  validate(options);
  const double d = options.model_error;
  const ThirdOrderPlant model = nominal.model();
  std::vector<TuningCase> cases;
  cases.push_back({.name = "nominal", .scenario = nominal});

  TuningCase high{.name = "model_high", .scenario = nominal};
  high.scenario.controller_model = perturbed_model(model, d);
  cases.push_back(std::move(high));

  TuningCase low{.name = "model_low", .scenario = nominal};
  low.scenario.controller_model = perturbed_model(model, -d);
  cases.push_back(std::move(low));

  TuningCase disturbed{.name = "disturbance_x2", .scenario = nominal};
  disturbed.scenario.disturbance = scaled_disturbance(nominal.disturbance, options.disturbance_factor);
  disturbed.name = "disturbance_x" + [&] {
    std::ostringstream f;
    f << options.disturbance_factor;
    return f.str();
  }();
  cases.push_back(std::move(disturbed));

  cases.push_back({.name = "noise", .scenario = nominal, .noise = options.noise});
  return cases;
}

}  // namespace fsmc::tuning
