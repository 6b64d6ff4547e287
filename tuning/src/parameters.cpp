#include "fsmc/tuning/parameters.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/core/gain_fields.hpp"
#include "fsmc/core/parse_number.hpp"
#include "messages.hpp"

namespace fsmc::tuning {

namespace {

//! The law's boxes (laws/<name>.hpp), each completed from the gain of that name: unit, domain
//! (from the gain's rule) and where it lives. A box that names no gain of the law does not compile.
template <ControllerKind K>
constexpr auto table() {
  constexpr auto& gains = law_gain_fields<K>;
  constexpr auto& boxes = Law<K>::boxes;
  std::array<ParameterDefinition, boxes.size()> rows{};
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    // Found by index, not by pointer: GCC's UBSan instruments a pointer's comparison with
    // nullptr, which then is no longer a constant expression.
    std::size_t found = gains.size();
    for (std::size_t j = 0; j < gains.size(); ++j)
      if (gains[j].name == boxes[i].name) found = j;
    if (found == gains.size()) throw std::logic_error("a tuning box names a gain the controller does not have");
    const ControllerGainField& gain = gains[found];
    rows[i] = {.name = gain.name,
               .unit = gain.unit,
               .lower = boxes[i].lower,
               .upper = boxes[i].upper,
               .scale = boxes[i].scale,
               .domain_min = 0.0,
               .domain_min_included = gain.rule == GainRule::non_negative,
               .domain_max = boxes[i].domain_max,
               .field = gain.value};
  }
  return rows;
}

template <ControllerKind K>
constexpr auto law_table = table<K>();

// Reading through the table's accessor; the accessor only forms a reference, it never writes.
double read(const Parameter& p, const ControllerGains& gains) {
  return p.field(const_cast<ControllerGains&>(gains));
}

void check_domain(const ParameterDefinition& d, double v, const std::string& what) {
  const bool above_min = d.domain_min_included ? v >= d.domain_min : v > d.domain_min;
  if (!std::isfinite(v) || !above_min || v > d.domain_max) {
    std::string expected = std::string(d.domain_min_included ? ">= " : "> ") + format_number(d.domain_min);
    if (d.domain_max < 1e300) expected += " and <= " + format_number(d.domain_max);
    throw InputError("parameter " + std::string(d.name) + ": " + what + " must be finite and " + expected +
                     ", got " + format_number(v));
  }
}

//! An empty field is no number (the caller says what was missing); anything else must be one.
std::optional<double> optional_number(std::string_view text, const std::string& context) {
  if (text.empty()) return std::nullopt;
  return fsmc::parse_number(text, context);
}

}  // namespace

std::span<const ParameterDefinition> parameter_table(ControllerKind kind) noexcept {
  return visit_law(kind, []<ControllerKind K>(LawTag<K>) { return std::span<const ParameterDefinition>(law_table<K>); });
}

ParameterSetting parse_parameter_setting(std::string_view text, bool fixed_value, const std::string& what) {
  const std::string context = what + " " + std::string(text);
  const auto equals = text.find('=');
  if (equals == std::string_view::npos || equals == 0)
    throw InputError(context + ": expected NAME=" + (fixed_value ? "VALUE" : "LOWER:UPPER[:log|linear]"));
  ParameterSetting setting{.name = std::string(text.substr(0, equals))};
  std::string_view rest = text.substr(equals + 1);
  if (fixed_value) {
    setting.fixed = optional_number(rest, context);
    if (!setting.fixed) throw InputError(context + ": expected NAME=VALUE");
    return setting;
  }
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const auto colon = rest.find(':', start);
    fields.push_back(rest.substr(start, colon == std::string_view::npos ? std::string_view::npos : colon - start));
    if (colon == std::string_view::npos) break;
    start = colon + 1;
  }
  if (fields.size() < 2 || fields.size() > 3)
    throw InputError(context + ": expected NAME=LOWER:UPPER[:log|linear]");
  setting.lower = optional_number(fields[0], context);
  setting.upper = optional_number(fields[1], context);
  if (fields.size() == 3) setting.scale = parse_enum<ParameterScale>(fields[2], context + ": the scale");
  return setting;
}

ParameterSpace::ParameterSpace(ControllerKind kind, const ControllerGains& start,
                               std::span<const ParameterSetting> settings)
    : kind_(kind), start_gains_(start) {
  const auto table = parameter_table(kind);
  if (table.empty())
    throw InputError("the " + std::string(to_string(kind)) + " controller has no parameter table to tune");
  for (const ParameterSetting& s : settings) {
    const bool known = std::any_of(table.begin(), table.end(), [&](const auto& d) { return d.name == s.name; });
    if (!known) {
      std::string names;
      for (const auto& d : table) names += (names.empty() ? "" : ", ") + std::string(d.name);
      throw InputError("parameter '" + s.name + "' is not a parameter of the " + std::string(to_string(kind)) +
                       " controller (expected one of " + names + ")");
    }
  }

  for (const ParameterDefinition& d : table) {
    Parameter p{.name = std::string(d.name),
                .unit = std::string(d.unit),
                .lower = d.lower,
                .upper = d.upper,
                .scale = d.scale,
                .field = d.field};
    std::optional<double> fixed;
    for (const ParameterSetting& s : settings) {
      if (s.name != d.name) continue;
      if (s.lower) p.lower = *s.lower;
      if (s.upper) p.upper = *s.upper;
      if (s.scale) p.scale = *s.scale;
      if (s.fixed) fixed = s.fixed;
    }
    check_domain(d, p.lower, "the lower bound");
    check_domain(d, p.upper, "the upper bound");
    if (p.lower > p.upper)
      throw InputError("parameter " + p.name + ": the lower bound " + format_number(p.lower) + " is above the upper bound " +
                       format_number(p.upper));
    if (p.scale == ParameterScale::log && p.lower <= 0.0)
      throw InputError("parameter " + p.name + ": a log scale needs a lower bound > 0, got " + format_number(p.lower));
    p.given = read(p, start);
    if (fixed) {
      check_domain(d, *fixed, "the fixed value");
      p.fixed = true;
      p.start = *fixed;
    } else {
      // A box of one point is a fixed parameter in all but name; the optimisers need a width.
      p.fixed = p.lower == p.upper;
      p.start = std::clamp(p.given, p.lower, p.upper);
    }
    p.field(start_gains_) = p.start;
    if (!p.fixed) free_.push_back(parameters_.size());
    parameters_.push_back(std::move(p));
  }
  if (free_.empty())
    throw InputError("nothing to tune: every parameter of the " + std::string(to_string(kind)) +
                     " controller is fixed");
}

std::vector<double> ParameterSpace::start_point() const {
  std::vector<double> x;
  x.reserve(free_.size());
  for (std::size_t i : free_) x.push_back(coordinate_of(i, parameters_[i].start));
  return x;
}

double ParameterSpace::value_at(std::size_t i, double x) const noexcept {
  const Parameter& p = parameters_[i];
  if (p.fixed) return p.start;
  const double t = std::clamp(x, 0.0, 1.0);
  // The ends are returned exactly, so that a bound is reachable bit for bit.
  if (t == 0.0) return p.lower;
  if (t == 1.0) return p.upper;
  const double v = p.scale == ParameterScale::log ? p.lower * std::pow(p.upper / p.lower, t)
                                                   : p.lower + t * (p.upper - p.lower);
  return std::clamp(v, p.lower, p.upper);
}

double ParameterSpace::coordinate_of(std::size_t i, double v) const noexcept {
  const Parameter& p = parameters_[i];
  if (p.fixed || p.upper == p.lower) return 0.0;
  const double c = std::clamp(v, p.lower, p.upper);
  const double t = p.scale == ParameterScale::log ? std::log(c / p.lower) / std::log(p.upper / p.lower)
                                                  : (c - p.lower) / (p.upper - p.lower);
  return std::clamp(t, 0.0, 1.0);
}

ControllerGains ParameterSpace::gains_at(std::span<const double> x) const {
  if (x.size() != free_.size())
    throw InputError("tuning: a search point has " + std::to_string(x.size()) + " coordinates, expected " +
                     std::to_string(free_.size()));
  ControllerGains gains = start_gains_;
  for (std::size_t j = 0; j < free_.size(); ++j) {
    const std::size_t i = free_[j];
    parameters_[i].field(gains) = value_at(i, x[j]);
  }
  return gains;
}

std::vector<double> ParameterSpace::values_at(std::span<const double> x) const {
  return values_of(gains_at(x));
}

std::vector<double> ParameterSpace::values_of(const ControllerGains& gains) const {
  std::vector<double> v;
  v.reserve(parameters_.size());
  for (const Parameter& p : parameters_) v.push_back(read(p, gains));
  return v;
}

}  // namespace fsmc::tuning
