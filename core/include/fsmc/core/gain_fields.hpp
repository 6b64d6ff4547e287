// Each controller's gains described once, field by field (as the study's summary_fields() describes
// a run's summary): the name the YAML files and `tune --param` use, the unit, the values the law
// accepts and the member that holds it. The scenario and gains YAML reader and writer (io) and
// the tuner's parameter tables (tuning) and the laws' validate() are all driven by these tables,
// so a new gain is one row here, and a gain without a row does not compile (the static_asserts
// below).
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "fsmc/core/pid.hpp"
#include "fsmc/core/scenario.hpp"
#include "fsmc/core/sliding_mode.hpp"
#include "fsmc/core/sliding_surface.hpp"
#include "fsmc/core/super_twisting.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc {

//! The values a gain accepts; either way a finite number.
enum class GainRule { positive, non_negative };

//! One gain of the gains struct `Gains`.
template <typename Gains>
struct GainField {
  std::string_view name;  //!< as in the YAML files and --param: "c0", "input_scale"
  std::string_view unit;
  GainRule rule;
  double Gains::*member;
};

//! Checks `fields` of `gains` in their order, each by its rule: InputError "<field>.<name> must
//! be ..." for the first that breaks it.
template <typename Gains, std::size_t N>
void validate_fields(const Gains& gains, const std::array<GainField<Gains>, N>& fields, const std::string& field) {
  for (const GainField<Gains>& f : fields) {
    const std::string name = field + "." + std::string(f.name);
    switch (f.rule) {
      case GainRule::positive: require_positive(gains.*f.member, name); break;
      case GainRule::non_negative: require_non_negative(gains.*f.member, name); break;
    }
  }
}

//! The sliding surface, `surface: {c0: ..., c1: ...}` in the gains of every sliding-mode law.
inline constexpr std::array<GainField<SlidingSurface>, 2> surface_fields{{
    {"c0", "1/s^2", GainRule::positive, &SlidingSurface::c0},
    {"c1", "1/s", GainRule::positive, &SlidingSurface::c1},
}};

// The fields of each law beside its surface, in the order of the files (scenarios/paper.yaml).
inline constexpr std::array<GainField<ClassicSmcGains>, 3> classic_fields{{
    {"k", "V/(rad/s^2)", GainRule::non_negative, &ClassicSmcGains::k},
    {"epsilon", "V", GainRule::non_negative, &ClassicSmcGains::epsilon},
    {"disturbance_bound", "rad/s^3", GainRule::non_negative, &ClassicSmcGains::disturbance_bound},
}};

inline constexpr std::array<GainField<BoundaryLayerSmcGains>, 4> boundary_fields{{
    {"k", "V/(rad/s^2)", GainRule::non_negative, &BoundaryLayerSmcGains::k},
    {"epsilon", "V", GainRule::non_negative, &BoundaryLayerSmcGains::epsilon},
    {"disturbance_bound", "rad/s^3", GainRule::non_negative, &BoundaryLayerSmcGains::disturbance_bound},
    {"phi", "rad/s^2", GainRule::positive, &BoundaryLayerSmcGains::phi},
}};

inline constexpr std::array<GainField<FuzzySmcGains>, 4> fuzzy_fields{{
    {"k", "V/(rad/s^2)", GainRule::non_negative, &FuzzySmcGains::k},
    {"input_scale", "1/(rad/s^2)", GainRule::positive, &FuzzySmcGains::input_scale},
    {"output_scale", "V", GainRule::non_negative, &FuzzySmcGains::output_scale},
    {"spread_alpha", "1", GainRule::positive, &FuzzySmcGains::spread_alpha},
}};

inline constexpr std::array<GainField<SuperTwistingSmcGains>, 2> super_twisting_fields{{
    {"k1", "V/(rad/s^2)^0.5", GainRule::non_negative, &SuperTwistingSmcGains::k1},
    {"k2", "V/s", GainRule::non_negative, &SuperTwistingSmcGains::k2},
}};

inline constexpr std::array<GainField<PidGains>, 3> pid_fields{{
    {"kp", "V/rad", GainRule::non_negative, &PidGains::kp},
    {"ki", "V/(rad s)", GainRule::non_negative, &PidGains::ki},
    {"kd", "V s/rad", GainRule::non_negative, &PidGains::kd},
}};

// Every member has its row: a gains struct is its surface (if any) and its fields, all doubles.
static_assert(sizeof(SlidingSurface) == surface_fields.size() * sizeof(double));
static_assert(sizeof(ClassicSmcGains) == (surface_fields.size() + classic_fields.size()) * sizeof(double));
static_assert(sizeof(BoundaryLayerSmcGains) == (surface_fields.size() + boundary_fields.size()) * sizeof(double));
static_assert(sizeof(FuzzySmcGains) == (surface_fields.size() + fuzzy_fields.size()) * sizeof(double));
static_assert(sizeof(SuperTwistingSmcGains) == (surface_fields.size() + super_twisting_fields.size()) * sizeof(double));
static_assert(sizeof(PidGains) == pid_fields.size() * sizeof(double));

//! One gain of a controller kind, reached from ControllerGains: what a reader, a writer or the
//! tuner walks over without knowing which law it handles.
struct ControllerGainField {
  std::string_view name;
  std::string_view unit;
  GainRule rule;
  bool in_surface;                      //!< under the kind's `surface:` (c0, c1)
  double& (*value)(ControllerGains&);   //!< where it lives
};

namespace detail {

template <auto Gains, std::size_t I>
double& surface_gain(ControllerGains& g) noexcept {
  return (g.*Gains).surface.*(surface_fields[I].member);
}

template <auto Gains, const auto& Fields, std::size_t I>
double& own_gain(ControllerGains& g) noexcept {
  return (g.*Gains).*(Fields[I].member);
}

template <auto Gains, const auto& Fields, std::size_t... S, std::size_t... F>
constexpr auto controller_gain_fields(std::index_sequence<S...>, std::index_sequence<F...>) {
  return std::array<ControllerGainField, sizeof...(S) + sizeof...(F)>{{
      ControllerGainField{surface_fields[S].name, surface_fields[S].unit, surface_fields[S].rule, true,
                          &surface_gain<Gains, S>}...,
      ControllerGainField{Fields[F].name, Fields[F].unit, Fields[F].rule, false, &own_gain<Gains, Fields, F>}...,
  }};
}

//! The surface's fields (when the law has a surface), then the law's own.
template <auto Gains, const auto& Fields>
constexpr auto controller_gain_fields() {
  using G = std::remove_cvref_t<decltype(std::declval<ControllerGains&>().*Gains)>;
  constexpr bool has_surface = requires(const G& g) { g.surface; };
  return controller_gain_fields<Gains, Fields>(std::make_index_sequence<has_surface ? surface_fields.size() : 0>{},
                                               std::make_index_sequence<Fields.size()>{});
}

}  // namespace detail

inline constexpr auto classic_gain_fields = detail::controller_gain_fields<&ControllerGains::classic, classic_fields>();
inline constexpr auto boundary_gain_fields = detail::controller_gain_fields<&ControllerGains::boundary, boundary_fields>();
inline constexpr auto fuzzy_gain_fields = detail::controller_gain_fields<&ControllerGains::fuzzy, fuzzy_fields>();
inline constexpr auto super_twisting_gain_fields =
    detail::controller_gain_fields<&ControllerGains::super_twisting, super_twisting_fields>();
inline constexpr auto pid_gain_fields = detail::controller_gain_fields<&ControllerGains::pid, pid_fields>();

//! Every gain of `kind`: its surface's first (c0, c1), then its own, in the order of the files.
[[nodiscard]] constexpr std::span<const ControllerGainField> controller_gain_fields(ControllerKind kind) noexcept {
  switch (kind) {
    case ControllerKind::classic: return classic_gain_fields;
    case ControllerKind::boundary: return boundary_gain_fields;
    case ControllerKind::fuzzy: return fuzzy_gain_fields;
    case ControllerKind::super_twisting: return super_twisting_gain_fields;
    case ControllerKind::pid: return pid_gain_fields;
  }
  return {};
}

}  // namespace fsmc
