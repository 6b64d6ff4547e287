#include "fsmc/identification/record_agreement.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <boost/math/distributions/chi_squared.hpp>

#include "fsmc/core/printf_string.hpp"
#include "identification_report.hpp"

namespace fsmc::identification {

namespace {

struct Estimate {
  double value = 0.0;
  double standard_error = 0.0;
};

//! The fit's estimate of the quantity `name` (a coefficient, or a combination by its name).
std::optional<Estimate> estimate_of(const IdentificationResult& fit, const std::string& name) {
  for (const CoefficientEstimate& c : fit.coefficients)
    if (c.estimated && c.name == name) return Estimate{c.value, c.standard_error};
  for (const DerivedQuantity& d : fit.combinations)
    if (d.name + " " + d.formula == name) return Estimate{d.value, d.standard_error};
  return std::nullopt;
}

std::vector<std::string> quantity_names(const IdentificationResult& fit) {
  std::vector<std::string> names;
  for (const CoefficientEstimate& c : fit.coefficients)
    if (c.estimated) names.push_back(c.name);
  for (const DerivedQuantity& d : fit.combinations) names.push_back(d.name + " " + d.formula);
  return names;
}

QuantityAcrossRecords across(const std::string& name, const std::vector<Estimate>& estimates) {
  QuantityAcrossRecords q{.name = name};
  double weights = 0.0, weighted = 0.0;
  for (const Estimate& e : estimates) {
    q.values.push_back(e.value);
    q.standard_errors.push_back(e.standard_error);
    const double w = 1.0 / (e.standard_error * e.standard_error);
    weights += w;
    weighted += w * e.value;
  }
  q.weighted_mean = weighted / weights;
  const double n = static_cast<double>(estimates.size());
  const double mean = std::accumulate(q.values.begin(), q.values.end(), 0.0) / n;
  for (const Estimate& e : estimates) {
    q.spread += (e.value - mean) * (e.value - mean);
    q.chi_square += std::pow((e.value - q.weighted_mean) / e.standard_error, 2);
  }
  q.spread = std::sqrt(q.spread / (n - 1.0));
  q.chi_square_99 = boost::math::quantile(boost::math::chi_squared(n - 1.0), 0.99);
  q.birge_ratio = std::sqrt(q.chi_square / (n - 1.0));
  q.agrees = q.chi_square <= q.chi_square_99;
  return q;
}

std::vector<std::string> warnings_of(const RecordAgreement& a) {
  std::vector<std::string> disagree, ratios, repeat;
  for (const QuantityAcrossRecords& q : a.quantities) {
    if (q.agrees) {
      repeat.push_back(q.name);
    } else {
      disagree.push_back(q.name);
      ratios.push_back(printf_string("%.3g", q.birge_ratio));
    }
  }
  if (disagree.empty()) return {};
  return {"Across the records " + detail::join_words(a.records) + ", " + detail::join_words(disagree) + (disagree.size() == 1 ? " scatters " : " scatter ") +
          detail::join_words(ratios) +
          " times the standard errors each fit states (beyond their 99 % range): those errors cover each record's noise "
          "only, and the records differ by more (the plant changed between them, or the structure misses something: "
          "timing, friction, a nonlinearity). " +
          (repeat.empty() ? std::string("Nothing repeats within its errors.")
                          : "What repeats within its errors: " + detail::join_words(repeat) + ".")};
}

}  // namespace

bool RecordAgreement::all_agree() const {
  return std::all_of(quantities.begin(), quantities.end(), [](const QuantityAcrossRecords& q) { return q.agrees; });
}

std::string RecordAgreement::brief_report() const {
  std::ostringstream out;
  out << "  across " << records.size() << " records fitted alike (" << detail::join_words(records)
      << "): each record's value +- its stated error; the spread and how many stated errors it is\n";
  for (const QuantityAcrossRecords& q : quantities) {
    out << "    " << q.name << ":";
    for (std::size_t i = 0; i < q.values.size(); ++i)
      out << (i == 0 ? " " : ", ") << printf_string("%.6g +- %.3g", q.values[i], q.standard_errors[i]);
    out << printf_string("; spread %.3g (%.3g stated errors): ", q.spread, q.birge_ratio)
        << (q.agrees ? "agrees" : "DISAGREES") << "\n";
  }
  return out.str();
}

RecordAgreement compare_records(const std::vector<IdentificationResult>& fits, const std::vector<std::string>& records) {
  if (fits.size() < 2 || records.size() != fits.size())
    throw std::invalid_argument("compare_records: expected two or more fits, one name each");
  RecordAgreement a{.records = records};
  for (const std::string& name : quantity_names(fits.front())) {
    std::vector<Estimate> estimates;
    for (const IdentificationResult& fit : fits)
      if (const auto e = estimate_of(fit, name); e && std::isfinite(e->value) && std::isfinite(e->standard_error) &&
                                                 e->standard_error > 0.0)
        estimates.push_back(*e);
    if (estimates.size() == fits.size()) a.quantities.push_back(across(name, estimates));
  }
  a.warnings = warnings_of(a);
  return a;
}

}  // namespace fsmc::identification
