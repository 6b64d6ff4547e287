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


constexpr auto linear = ParameterScale::linear;
constexpr auto log = ParameterScale::log;

//! One row of a tuning table: the gain (by its name in core/gain_fields.hpp) and its box.
struct Box {
  std::string_view name;
  double lower;
  double upper;
  ParameterScale scale;
  double domain_max = 1e300;  //!< where the search must stop short of what the law accepts
};

//! The rows of `boxes`, each completed from the gain of that name: unit, domain (from the gain's
//! rule) and where it lives. A name the kind has no gain of does not compile.
template <std::size_t N>
constexpr std::array<ParameterDefinition, N> table(std::span<const ControllerGainField> gains,
                                                   const std::array<Box, N>& boxes) {
  std::array<ParameterDefinition, N> rows{};
  for (std::size_t i = 0; i < N; ++i) {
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

// The default boxes, for the paper's servo (b0 ~ 3007 rad/s^3/V, h = 1 ms) and gains of that
// order; a user with another plant narrows or widens them with --param.
// - c0, c1: the sliding dynamics s^2 + c1 s + c0; the hand-picked 1e4, 200 is a double root at
//   -100 rad/s. The box spans roots from ~1 rad/s to beyond what a 1 kHz loop can follow (c1 up
//   to 2000), so both the sluggish and the divergent ends are in it: the objective must cope.
// - k: -k S gives dS/dt = -b0 k S, a discrete-time pole at 1 - b0 k h; it leaves the unit circle
//   near k = 2 / (b0 h) ~ 0.67, so [0, 1] includes the unstable end. Linear: 0 is meaningful.
// - epsilon: the switching margin on top of D / b0 ~ 0.67 V; linear from 0.
// - phi, input_scale, output_scale: scale factors, searched by ratio over four decades.
// - spread_alpha: the fuzzy centres 3 sgn(k)(|k|/3)^alpha; [1/3, 3] goes from centres packed at
//   the ends to centres packed at 0.
// - super-twisting k1, k2: by ratio over four decades around the shipped 0.3, 20. The classic
//   conditions (b0 k2 > |d'|, b0 k1 >= 1.5 sqrt(b0 k2)) for the paper's disturbance ask k2 of
//   ~10 V/s and k1 of ~0.1; both ends of the box break them, one by too little gain, the other by
//   a v' that the 1 kHz loop turns into chattering.
// - PID: kp, ki by ratio around the shipped 1500, 30000; kd linear from 0.
constexpr Box c0_box{"c0", 1e2, 1e6, log}, c1_box{"c1", 10.0, 2000.0, log};
constexpr Box k_box{"k", 0.0, 1.0, linear}, epsilon_box{"epsilon", 0.0, 1.0, linear};

constexpr auto classic_table = table(classic_gain_fields, std::array{c0_box, c1_box, k_box, epsilon_box});
constexpr auto boundary_table =
    table(boundary_gain_fields, std::array{c0_box, c1_box, k_box, epsilon_box, Box{"phi", 0.01, 100.0, log}});
constexpr auto fuzzy_table = table(fuzzy_gain_fields, std::array{c0_box, c1_box, k_box, Box{"input_scale", 0.01, 100.0, log},
                                                                 Box{"output_scale", 0.01, 100.0, log},
                                                                 // Beyond alpha ~ 600 the inner centres underflow
                                                                 // onto 0 and the rule base refuses them.
                                                                 Box{"spread_alpha", 1.0 / 3.0, 3.0, log, 100.0}});
constexpr auto super_twisting_table =
    table(super_twisting_gain_fields, std::array{c0_box, c1_box, Box{"k1", 3e-3, 30.0, log}, Box{"k2", 0.2, 2000.0, log}});
constexpr auto pid_table = table(pid_gain_fields, std::array{Box{"kp", 10.0, 1e5, log}, Box{"ki", 10.0, 1e6, log},
                                                             Box{"kd", 0.0, 100.0, linear}});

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
  // One row per controller kind; a kind without a table cannot be tuned (ParameterSpace says so).
  switch (kind) {
    case ControllerKind::classic: return classic_table;
    case ControllerKind::boundary: return boundary_table;
    case ControllerKind::fuzzy: return fuzzy_table;
    case ControllerKind::super_twisting: return super_twisting_table;
    case ControllerKind::pid: return pid_table;
  }
  return {};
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
