// What the tuner may change, controller by controller, as tables: each row names one gain, gives
// its default search box and scale, the domain the control law accepts, and where the value lives
// in ControllerGains. The name, unit, domain and place come from the gain's row, and the box from
// the law's own file (core/laws/<name>.hpp); nothing in the tuner knows which controller it tunes.
//
// The optimiser never sees gains: it works on the free parameters only, each mapped onto [0, 1],
//   linear: v = lower + x (upper - lower),   log: v = lower (upper / lower)^x,
// so that every coordinate is equally long for DIRECT's boxes, CRS2's population and BOBYQA's trust
// region, and a log-scaled gain moves by ratios. Bounds that the law's domain forbids are input
// errors: c0 and c1 must stay > 0, which keeps s^2 + c1 s + c0 Hurwitz by construction.

#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fsmc/core/enum_names.hpp"
#include "fsmc/core/gain_field.hpp"
#include "fsmc/core/scenario.hpp"

namespace fsmc::tuning {

//! How the tuner steps through a box (core/gain_field.hpp, where each law's boxes are given).
using ParameterScale = fsmc::ParameterScale;

//! One row of a controller's table.
struct ParameterDefinition {
  std::string_view name;  //!< as in the gains YAML: "c0", "input_scale"
  std::string_view unit;
  double lower = 0.0;  //!< default search box
  double upper = 1.0;
  ParameterScale scale = ParameterScale::linear;
  //! The law's domain: value > domain_min (or >= when domain_min_included), value <= domain_max.
  double domain_min = 0.0;
  bool domain_min_included = true;
  double domain_max = 1e300;
  //! Where the value lives in the gains.
  double& (*field)(ControllerGains&) = nullptr;
};

//! The table of one controller kind, in the order the search vector uses.
[[nodiscard]] std::span<const ParameterDefinition> parameter_table(ControllerKind kind) noexcept;

//! A user's change to one row: any of its bounds or scale, or holding it fixed at a value.
struct ParameterSetting {
  std::string name;
  std::optional<double> lower;
  std::optional<double> upper;
  std::optional<ParameterScale> scale;
  std::optional<double> fixed;
};

//! "c0=100:1e5", "c0=100:1e5:log", "k=:0.5" (one bound), "k=0.2" with `fixed_value` (as --fix
//! gives it). Throws InputError naming `what` (e.g. "--param") and the text.
[[nodiscard]] ParameterSetting parse_parameter_setting(std::string_view text, bool fixed_value,
                                                       const std::string& what);

//! One parameter as the search uses it ("given vs used": `given` is the starting gains' value,
//! `start` the one the search starts from after clamping into the box, or the fixed value).
struct Parameter {
  std::string name;
  std::string unit;
  double lower = 0.0;
  double upper = 0.0;
  ParameterScale scale = ParameterScale::linear;
  bool fixed = false;
  double given = 0.0;
  double start = 0.0;
  double& (*field)(ControllerGains&) = nullptr;
};

//! The map between the optimiser's unit box (free parameters only) and the controller's gains.
class ParameterSpace {
public:
  //! Applies `settings` (in order; later ones win) to the kind's table. Throws InputError for an
  //! unknown name, lower > upper, a bound or fixed value outside the law's domain, a log scale
  //! with lower <= 0, or nothing left to tune.
  ParameterSpace(ControllerKind kind, const ControllerGains& start,
                 std::span<const ParameterSetting> settings = {});

  [[nodiscard]] ControllerKind kind() const noexcept { return kind_; }
  [[nodiscard]] const std::vector<Parameter>& parameters() const noexcept { return parameters_; }
  //! Indices into parameters() of the free ones, in search-vector order.
  [[nodiscard]] const std::vector<std::size_t>& free_indices() const noexcept { return free_; }
  [[nodiscard]] std::size_t free_count() const noexcept { return free_.size(); }

  //! The starting gains with every parameter at its `start` (clamped or fixed) value.
  [[nodiscard]] const ControllerGains& start_gains() const noexcept { return start_gains_; }
  //! start_gains() in search coordinates.
  [[nodiscard]] std::vector<double> start_point() const;

  //! Value of parameter i (index into parameters()) at search coordinate x in [0, 1] (clamped).
  [[nodiscard]] double value_at(std::size_t i, double x) const noexcept;
  //! Search coordinate of parameter i's value v (clamped into the box).
  [[nodiscard]] double coordinate_of(std::size_t i, double v) const noexcept;

  //! The gains at search point x (x.size() == free_count()).
  [[nodiscard]] ControllerGains gains_at(std::span<const double> x) const;
  //! Every parameter's value (fixed ones included), in table order, at search point x.
  [[nodiscard]] std::vector<double> values_at(std::span<const double> x) const;
  //! The value of every parameter in `gains`, in table order.
  [[nodiscard]] std::vector<double> values_of(const ControllerGains& gains) const;

private:
  ControllerKind kind_;
  std::vector<Parameter> parameters_;
  std::vector<std::size_t> free_;
  ControllerGains start_gains_;
};

}  // namespace fsmc::tuning
