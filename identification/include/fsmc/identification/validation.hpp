// A fit judged on records it was not fitted to: MATLAB's compare, for the models of
// servo_model.hpp. The fitted model runs over the validation record from the initial state that
// suits that record best (y is linear in x0 for a fixed model: least squares, so a record cut out
// of a longer run is judged fairly), and the fit percentage and the residual tests are those of
// that simulation. A model that fits its own record at 99.8 % and another at 6 % has learnt the
// record, not the plant.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "fsmc/core/sampled_record.hpp"
#include "fsmc/identification/identify.hpp"
#include "fsmc/identification/residual_tests.hpp"

namespace fsmc::identification {

struct ValidationResult {
  std::string name;  //!< the record's name (a file), for the report
  std::size_t samples = 0;
  //! \f$ 100 (1 - \|y - \hat y\| / \|y - \bar y\|) \f$, %.
  double fit_percent = 0.0;
  Eigen::Vector3d initial_state = Eigen::Vector3d::Zero();  //!< estimated on this record, SI
  std::vector<double> fitted_output;
  ResidualTests residual_tests;
};

//! The fit's model on a valid record (InputError naming "`name`.<column>[k]" otherwise).
[[nodiscard]] ValidationResult validate_fit(const IdentificationResult& fit, const SampledRecord& record,
                                            const std::string& name = "validation");

}  // namespace fsmc::identification
