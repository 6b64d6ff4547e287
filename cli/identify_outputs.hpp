// `fuzzysmc identify`'s outputs, apart from its modes (identify_command.cpp): the figure of a fit,
// the plant record written with --out, and the result as --json prints it.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "fsmc/core/sampled_record.hpp"
#include "fsmc/identification/identify.hpp"
#include "fsmc/identification/validation.hpp"
#include "fsmc/io/plant_yaml.hpp"

namespace fsmc::cli {

//! A validation record and what the fit predicted of it, for the figure.
using Validation = std::pair<const SampledRecord*, const identification::ValidationResult*>;

//! The PNG bytes of measured vs fitted output and the residual, then one panel per validation
//! record (measured vs predicted from its own initial state), drawn in a private folder
//! (io::render_png_bytes; gnuplot was required before the fit).
[[nodiscard]] std::string fit_png(const SampledRecord& data, const identification::IdentificationResult& r,
                                  const std::string& title, const std::vector<Validation>& validation = {});

//! `name` with the unit of the fitted output: "_rad" for an angle record, "_rad_s" for a speed
//! record (whose residual and noise are speeds).
[[nodiscard]] std::string output_key(const std::string& name, const identification::IdentificationResult& r);

//! The plant file's record of a fit: the plant, its errors, and where it came from.
[[nodiscard]] io::PlantRecord plant_record(const identification::IdentificationResult& r, const std::string& source,
                                           const std::string& command);

[[nodiscard]] nlohmann::json coefficients_json(const std::array<identification::CoefficientEstimate, 4>& coefficients);
[[nodiscard]] nlohmann::json combinations_json(const std::vector<identification::DerivedQuantity>& combinations);
//! The correlation matrix as rows, each named by its parameter.
[[nodiscard]] nlohmann::json correlation_json(const std::vector<std::string>& names, const Eigen::MatrixXd& m);
//! The result as `identify --json` prints it.
[[nodiscard]] nlohmann::json result_json(const identification::IdentificationResult& r);

}  // namespace fsmc::cli
