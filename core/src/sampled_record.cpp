#include "fsmc/core/sampled_record.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"

namespace fsmc {

namespace {

//! Three digits: enough to show a magnitude, short enough for a one-line message.
std::string short_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

RecordIssue issue(RecordColumn column, std::size_t index, std::string what) {
  return {.column = column, .index = index, .what = std::move(what)};
}

//! A record whose magnitudes would make its fit's statistics meaningless. A third-order plant's
//! coefficients scale as a_k ~ h^-k and b0 ~ |y| / (|u| h^3). With the mean step h within
//! [1e-9, 1e6] s and the peaks of |u| and |y| within [1e-30, 1e30], every coefficient lies within
//! 1e-78 .. 1e87, so that its square (the unit of a variance) is a normal double; outside, the
//! squares overflow or underflow and a fit reports infinite errors or a residual of 0.
std::optional<RecordIssue> magnitude_issue(const SampledRecord& data) {
  constexpr double least_peak = 1e-30, largest_peak = 1e30, least_step_s = 1e-9, largest_step_s = 1e6;
  const std::size_t n = data.t.size();
  const double h = data.sample_time_s();
  if (n >= 2 && !(h >= least_step_s && h <= largest_step_s))
    return issue(RecordColumn::t, n - 1,
                 "the mean sample step is " + short_number(h) + " s, outside [1e-09, 1e+06] s: is t in seconds?");
  for (const auto& [column, values] : {std::pair{RecordColumn::u, &data.u}, std::pair{RecordColumn::y, &data.y}}) {
    const auto peak = std::max_element(values->begin(), values->end(),
                                       [](double a, double b) { return std::abs(a) < std::abs(b); });
    if (peak == values->end() || *peak == 0.0) continue;  // (a zero output is the fit's to refuse)
    const double magnitude = std::abs(*peak);
    if (magnitude < least_peak || magnitude > largest_peak)
      return issue(column, static_cast<std::size_t>(peak - values->begin()),
                   "the largest magnitude is " + short_number(magnitude) +
                       ", outside [1e-30, 1e+30]: a fit's statistics would overflow or underflow; give the column "
                       "in other units");
  }
  return std::nullopt;
}

}  // namespace

double SampledRecord::sample_time_s() const noexcept {
  if (t.size() < 2) return 0.0;
  return (t.back() - t.front()) / static_cast<double>(t.size() - 1);
}

bool SampledRecord::uniformly_sampled(double relative_tolerance) const noexcept {
  const double h = sample_time_s();
  for (std::size_t k = 1; k < t.size(); ++k)
    if (!(std::abs(t[k] - t[k - 1] - h) <= relative_tolerance * h)) return false;
  return true;
}

SampledRecord make_sampled_record(double sample_time_s, std::vector<double> u, std::vector<double> y, double t0_s) {
  if (u.size() != y.size())
    throw InputError("record: u has " + std::to_string(u.size()) + " samples but y has " + std::to_string(y.size()));
  if (!std::isfinite(sample_time_s) || sample_time_s <= 0.0)
    throw InputError("record: sample_time_s must be finite and > 0, got " + format_number(sample_time_s));
  SampledRecord data{.t = std::vector<double>(u.size()), .u = std::move(u), .y = std::move(y)};
  // t0 + k h rather than a running sum, so that rounding does not accumulate along the record.
  for (std::size_t k = 0; k < data.t.size(); ++k) data.t[k] = t0_s + static_cast<double>(k) * sample_time_s;
  return data;
}

std::optional<RecordIssue> find_issue(const SampledRecord& data, const RecordRequirements& requirements) {
  const std::size_t n = data.t.size();
  if (data.u.size() != n)
    return issue(RecordColumn::u, std::min(n, data.u.size()),
                 "has " + std::to_string(data.u.size()) + " samples but t has " + std::to_string(n));
  if (data.y.size() != n)
    return issue(RecordColumn::y, std::min(n, data.y.size()),
                 "has " + std::to_string(data.y.size()) + " samples but t has " + std::to_string(n));
  if (n < requirements.min_samples)
    return RecordIssue{.column = std::nullopt,
                       .index = n == 0 ? 0 : n - 1,
                       .what = "only " + std::to_string(n) + " samples, at least " +
                               std::to_string(requirements.min_samples) +
                               " are needed to identify a third-order plant"};
  for (std::size_t k = 0; k < n; ++k) {
    for (const auto& [column, values] : {std::pair{RecordColumn::t, &data.t}, std::pair{RecordColumn::u, &data.u},
                                         std::pair{RecordColumn::y, &data.y}}) {
      const double value = (*values)[k];
      if (!std::isfinite(value)) return issue(column, k, "expected a finite number, got " + format_number(value));
    }
  }
  for (std::size_t k = 1; k < n; ++k)
    if (!(data.t[k] > data.t[k - 1]))
      return issue(
          RecordColumn::t, k,
          "time must increase strictly, got " + format_number(data.t[k]) + " after " + format_number(data.t[k - 1]));
  const double h = data.sample_time_s();
  for (std::size_t k = 1; requirements.sampling_tolerance && k < n; ++k) {
    const double step = data.t[k] - data.t[k - 1];
    if (std::abs(step - h) > *requirements.sampling_tolerance * h) {
      std::ostringstream what;
      what << "irregular sampling: step " << step << " s differs from the mean step " << h << " s by "
           << 100.0 * std::abs(step - h) / h << " % (at most " << 100.0 * *requirements.sampling_tolerance
           << " % is accepted)";
      return issue(RecordColumn::t, k, what.str());
    }
  }
  // A constant non-zero u is a step at t_0 from rest, and informative; u = 0 throughout is not.
  if (std::all_of(data.u.begin(), data.u.end(), [](double v) { return v == 0.0; }))
    return issue(RecordColumn::u, 0,
                 "the input is zero on every sample: from rest nothing is excited, so there is nothing to identify");
  return magnitude_issue(data);
}

void validate(const SampledRecord& data, const std::string& field, const RecordRequirements& requirements) {
  const auto problem = find_issue(data, requirements);
  if (!problem) return;
  if (!problem->column) throw InputError(field + ": " + problem->what);
  throw InputError(field + "." + std::string(to_string(*problem->column)) + "[" + std::to_string(problem->index) +
                   "]: " + problem->what);
}

}  // namespace fsmc
