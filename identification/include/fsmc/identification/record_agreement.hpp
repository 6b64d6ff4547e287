// Do the records of one plant agree? The same model fitted alike to several records (the fitted
// record and each --validate record) should give each coefficient within the errors each fit
// states. Those errors come from the residuals of one record: they cover its noise, and nothing
// that changes from record to record or that the structure does not model (timing, friction, a
// drift of the plant). When the values scatter beyond them, the errors are too small for any
// use across records, and the quantities that do repeat are the ones to trust.
//
// For each quantity, with values v_i and stated errors s_i over n records:
//   the weighted mean m = sum(v_i / s_i^2) / sum(1 / s_i^2),
//   chi^2 = sum((v_i - m) / s_i)^2 with n - 1 degrees of freedom,
//   the Birge ratio sqrt(chi^2 / (n - 1)): how many stated errors the values actually scatter;
// the quantity agrees when chi^2 is within the 99 % quantile of its distribution.
#pragma once

#include <string>
#include <vector>

#include "fsmc/identification/identify.hpp"

namespace fsmc::identification {

//! One coefficient (a0 when free, a1, a2, b0) or combination (velocity_gain b0/a1, ...) across records.
struct QuantityAcrossRecords {
  std::string name;                      //!< "a1", "velocity_gain b0/a1"
  std::vector<double> values;            //!< one per record, in the records' order
  std::vector<double> standard_errors;   //!< as each fit states it
  double weighted_mean = 0.0;
  double spread = 0.0;                   //!< the sample standard deviation of the values
  double chi_square = 0.0;
  double chi_square_99 = 0.0;            //!< the 99 % quantile with n - 1 degrees of freedom
  double birge_ratio = 0.0;              //!< sqrt(chi^2 / (n - 1))
  bool agrees = true;
};

struct RecordAgreement {
  std::vector<std::string> records;              //!< the records' names, the fitted one first
  std::vector<QuantityAcrossRecords> quantities;  //!< the coefficients first, then the combinations
  //! Plain words: which quantities disagree, what that means for their errors, and which repeat.
  std::vector<std::string> warnings;

  [[nodiscard]] bool all_agree() const;
  //! A table (quantity, each record's value and error, spread, Birge ratio, agrees) and the warnings.
  [[nodiscard]] std::string brief_report() const;
};

//! The quantities of `fits` (two or more fits of one structure, each of its own record, named by
//! `records`) compared across the records. A fit without a finite standard error for a quantity
//! leaves that quantity out. std::invalid_argument when fewer than two fits or the names do not
//! match them.
[[nodiscard]] RecordAgreement compare_records(const std::vector<IdentificationResult>& fits,
                                              const std::vector<std::string>& records);

}  // namespace fsmc::identification
