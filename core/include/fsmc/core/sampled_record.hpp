// A sampled input-output record of one servo, the data that identification fits: times t_k (s),
// the command u_k (V) held over [t_k, t_k+1) (zero-order hold) and the measured output y_k at t_k
// (rad for an angle, rad/s for a speed). It lives in core because io reads it (CSV) and
// identification consumes it, and neither of those may depend on the other.
//
// A record is taken as it comes: before t_0 the plant is at rest with u = 0 (unless the fit
// estimates the initial state), so a record whose u is constant and non-zero from the first
// sample is a step applied at t_0, the most common step record there is. The times may be
// irregular (an event-driven encoder log): the fit discretises the zero-order hold exactly for
// each interval.
//
// What a record must satisfy to be identified from (find_issue): the three columns of one
// length, at least `min_samples` rows, every value finite, t strictly increasing (and, only when
// the caller asks for it, uniformly sampled within `sampling_tolerance` of the mean step), and an
// input that is not zero on every sample (from rest, such a record shows nothing but the rest).
// An issue names the column and the sample, so the CSV reader can translate it into a
// file:line:column message.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fsmc/core/enum_names.hpp"

namespace fsmc {

//! What a record's y is.
enum class OutputKind {
  angle,  //!< the shaft angle, rad
  speed,  //!< its derivative, rad/s (a tachometer, an encoder's count rate)
};
template <>
struct EnumNames<OutputKind> {
  static constexpr std::array<EnumWord<OutputKind>, 2> words{{{OutputKind::angle, "angle"}, {OutputKind::speed, "speed"}}};
};

struct SampledRecord {
  std::vector<double> t;  //!< s, strictly increasing (not necessarily uniformly spaced)
  std::vector<double> u;  //!< V, held from t_k to t_k+1
  std::vector<double> y;  //!< rad (or rad/s for a speed record), measured at t_k

  [[nodiscard]] std::size_t size() const noexcept { return t.size(); }
  //! The mean step h = (t_n-1 - t_0) / (n - 1), s; 0 with fewer than two samples.
  [[nodiscard]] double sample_time_s() const noexcept;
  //! True when every step t_k+1 - t_k is within `relative_tolerance` of the mean step.
  [[nodiscard]] bool uniformly_sampled(double relative_tolerance = 1e-9) const noexcept;
};

//! t_k = t0 + k h for the given u and y (which must have one length; InputError otherwise).
[[nodiscard]] SampledRecord make_sampled_record(double sample_time_s, std::vector<double> u, std::vector<double> y,
                                                double t0_s = 0.0);

enum class RecordColumn { t, u, y };
template <>
struct EnumNames<RecordColumn> {
  static constexpr std::array<EnumWord<RecordColumn>, 3> words{
      {{RecordColumn::t, "t"}, {RecordColumn::u, "u"}, {RecordColumn::y, "y"}}};
};

struct RecordRequirements {
  //! Fewer samples than this cannot pin a third-order model with its initial state and noise.
  std::size_t min_samples = 50;
  //! Largest accepted |t_k+1 - t_k - h| / h, for a consumer that needs one sample time; none (the
  //! default): any strictly increasing times, as identification discretises every interval.
  std::optional<double> sampling_tolerance;
};

//! What is wrong with a record: the column and the sample it was found at, and why.
struct RecordIssue {
  std::optional<RecordColumn> column;  //!< none when the record as a whole is at fault (too short)
  std::size_t index = 0;               //!< the offending sample (0-based); for "too short", the last
  std::string what;                    //!< e.g. "expected a finite number, got nan"
};

//! The first problem found, in the order: lengths, size, finiteness (row by row), time order,
//! uniform sampling (when asked), an input zero on every sample, magnitudes that a fit's
//! statistics cannot carry (a mean step outside [1e-9, 1e6] s, a peak |u| or |y| outside
//! [1e-30, 1e30]); nullopt for a record fit to identify from.
[[nodiscard]] std::optional<RecordIssue> find_issue(const SampledRecord& data,
                                                    const RecordRequirements& requirements = {});

//! Throws InputError "`field`.<column>[<index>]: <what>" (or "`field`: <what>") on the first issue.
void validate(const SampledRecord& data, const std::string& field = "data",
              const RecordRequirements& requirements = {});

}  // namespace fsmc
