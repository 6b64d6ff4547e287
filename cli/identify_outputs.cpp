// identify's outputs (identify_outputs.hpp).
#include "identify_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "identify_record.hpp"
#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/identification/experiment_design.hpp"
#include "fsmc/identification/identify.hpp"
#include "fsmc/identification/motor_identification.hpp"
#include "fsmc/io/output_folder.hpp"
#include "fsmc/io/plant_yaml.hpp"
#include "fsmc/io/plot.hpp"
#include "fsmc/io/record_csv.hpp"
#include "fsmc/io/results.hpp"
#include "fsmc/io/scenario_yaml.hpp"

namespace fsmc::cli {

using namespace fsmc::identification;
using nlohmann::json;

// ---- outputs ------------------------------------------------------------------------------------

//! The PNG bytes of measured vs fitted output and the residual, then one panel per validation
//! record (measured vs predicted from its own initial state), drawn in a private folder
//! (io::render_png_bytes; gnuplot was required before the fit).
std::string fit_png(const SampledRecord& data, const IdentificationResult& r, const std::string& title,
                    const std::vector<Validation>& validation) {
  const std::string unit = r.options.output == OutputKind::angle ? "rad" : "rad/s";
  std::vector<double> residual(data.size());
  for (std::size_t k = 0; k < data.size(); ++k) residual[k] = r.fitted_output[k] - data.y[k];
  char fit[64];
  std::snprintf(fit, sizeof fit, "fitted (fit %.2f %%)", r.fit_percent);
  io::Figure figure{.title = title, .columns = 1, .width_px = 1200,
                    .height_px = 900 + 350 * static_cast<int>(validation.size())};
  figure.panels.push_back(io::PlotPanel{
      .title = "measured and fitted output (" + r.structure_name() + ")",
      .x_label = "t (s)",
      .y_label = "y (" + unit + ")",
      .series = {{.title = "measured", .x = data.t, .y = data.y, .style = io::SeriesStyle::points, .color = "#7f7f7f"},
                 {.title = fit, .x = data.t, .y = r.fitted_output, .line_width = 2.0, .color = "#d62728"}},
      .legend_position = "top left"});
  figure.panels.push_back(io::PlotPanel{.title = "residual (fitted - measured)",
                                        .x_label = "t (s)",
                                        .y_label = "residual (" + unit + ")",
                                        .series = {{.title = "residual", .x = data.t, .y = residual}}});
  for (const auto& [record, v] : validation) {
    std::snprintf(fit, sizeof fit, "predicted (fit %.2f %%)", v->fit_percent);
    figure.panels.push_back(io::PlotPanel{
        .title = "validation: " + v->name + " (not fitted; its initial state estimated)",
        .x_label = "t (s)",
        .y_label = "y (" + unit + ")",
        .series = {{.title = "measured", .x = record->t, .y = record->y, .style = io::SeriesStyle::points,
                    .color = "#7f7f7f"},
                   {.title = fit, .x = record->t, .y = v->fitted_output, .line_width = 2.0, .color = "#1f77b4"}},
        .legend_position = "top left"});
  }
  return io::render_png_bytes(figure);
}

//! `name` with the unit of the fitted output: "_rad" for an angle record, "_rad_s" for a speed
//! record (whose residual and noise are speeds).
std::string output_key(const std::string& name, const IdentificationResult& r) {
  return name + (r.options.output == OutputKind::speed ? "_rad_s" : "_rad");
}

io::PlantRecord plant_record(const IdentificationResult& r, const std::string& source, const std::string& command) {
  io::PlantRecord record{.comment = "fuzzysmc identify: " + command + "\n" +
                                    "Read by `fuzzysmc simulate --plant` and `tune --plant` (only `plant:`).",
                         .plant = r.plant()};
  io::NumberSection errors{.key = "standard_errors"}, combinations{.key = "identifiable"};
  for (const CoefficientEstimate& c : r.coefficients) errors.values.emplace_back(c.name, c.standard_error);
  for (const DerivedQuantity& d : r.combinations) {
    combinations.values.emplace_back(d.name, d.value);
    combinations.values.emplace_back(d.name + "_standard_error", d.standard_error);
  }
  record.sections = {errors, combinations,
                     io::NumberSection{.key = "fit",
                                       .values = {{"fit_percent", r.fit_percent},
                                                  {output_key("residual_rms", r), r.residual_rms_rad},
                                                  {output_key("noise_std", r), r.noise_std_rad},
                                                  {"samples", static_cast<double>(r.samples())},
                                                  {"sample_time_s", r.sample_time_s},
                                                  {"delay_samples", static_cast<double>(r.delay_samples())}}}};
  if (r.options.estimate_initial_state)
    record.sections.push_back({.key = "initial_state",
                               .values = {{"y_rad", r.initial_state(0)},
                                          {"dy_rad_s", r.initial_state(1)},
                                          {"ddy_rad_s2", r.initial_state(2)}}});
  record.correlation_names = r.parameter_names;
  for (Eigen::Index i = 0; i < r.correlation.rows(); ++i) {
    record.correlation.emplace_back();
    for (Eigen::Index j = 0; j < r.correlation.cols(); ++j) record.correlation.back().push_back(r.correlation(i, j));
  }
  record.sections.push_back({.key = "model",
                             .values = {{"delay_s", r.model.delay_s},
                                        {"input_offset_v", r.model.input_offset_v},
                                        {"dead_zone_v", r.model.dead_zone_v},
                                        {"lift_pole_rad_s", r.lift_pole_rad_s()}}});
  record.provenance = {{"tool", "fuzzysmc identify"}, {"source", source}, {"structure", r.structure_name()},
                       {"output", std::string(to_string(r.options.output))}, {"a0", std::string(to_string(r.options.a0))},
                       {"robust_loss", std::string(to_string(r.options.loss))}, {"start", r.start.method},
                       {"termination", std::string(to_string(r.termination))},
                       {"budget", std::string(to_string(r.budget()))}, {"message", r.message}};
  return record;
}

// ---- JSON ---------------------------------------------------------------------------------------

json coefficients_json(const std::array<CoefficientEstimate, 4>& coefficients) {
  json j = json::object();
  for (const CoefficientEstimate& c : coefficients)
    j[c.name] = {{"value", c.value}, {"standard_error", c.standard_error}, {"estimated", c.estimated},
                 {"relative_standard_error", c.relative_standard_error()}};
  return j;
}

json combinations_json(const std::vector<DerivedQuantity>& combinations) {
  json j = json::array();
  for (const DerivedQuantity& d : combinations)
    j.push_back({{"name", d.name}, {"formula", d.formula}, {"unit", d.unit}, {"value", d.value},
                 {"standard_error", d.standard_error}});
  return j;
}

json correlation_json(const std::vector<std::string>& names, const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index k = 0; k < m.cols(); ++k) row.push_back(m(i, k));
    rows.push_back(row);
  }
  return {{"names", names}, {"matrix", rows}};
}

json result_json(const IdentificationResult& r) {
  json poles = json::array();
  const ThirdOrderPlant plant = r.plant();
  for (const auto& p : plant.poles()) poles.push_back({{"re", p.real()}, {"im", p.imag()}});
  json j = {{"plant", io::to_json(plant)},
            {"coefficients", coefficients_json(r.coefficients)},
            {"combinations", combinations_json(r.combinations)},
            {"correlation", correlation_json(r.parameter_names, r.correlation)},
            {"poles_rad_s", poles},
            {"fit_percent", r.fit_percent},
            {output_key("residual_rms", r), r.residual_rms_rad},
            {output_key("noise_std", r), r.noise_std_rad},
            {"samples", r.samples()},
            {"sample_time_s", r.sample_time_s},
            {"delay_samples", r.delay_samples()},
            {"solver", {{"termination", to_string(r.termination)}, {"budget", to_string(r.budget())}, {"message", r.message},
                        {"iterations", r.iterations}, {"fits", r.fits}, {"time_s", r.time_s}, {"start", r.start.method}}},
            {"warnings", r.warnings},
            {"feedback_test", {{"applicable", r.feedback.applicable}, {"lags", r.feedback.lags},
                               {"statistic", r.feedback.statistic}, {"threshold", r.feedback.threshold},
                               {"feedback", r.feedback.feedback()}}}};
  if (r.options.estimate_initial_state)
    j["initial_state"] = {{"value", {r.initial_state(0), r.initial_state(1), r.initial_state(2)}},
                          {"standard_error", {r.initial_state_standard_errors(0), r.initial_state_standard_errors(1),
                                              r.initial_state_standard_errors(2)}}};
  return j;
}

}  // namespace fsmc::cli
