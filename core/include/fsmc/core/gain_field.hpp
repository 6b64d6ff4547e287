// What a law's file describes its gains with, field by field (as the study's summary_fields()
// describes a run's summary): the name the YAML files and `tune --param` use, the unit, the
// values the law accepts and the member that holds it; and the box the tuner searches each in by
// default. The scenario and gains YAML reader and writer (io), the tuner's parameter tables
// (tuning) and the laws' validate() are all driven by these rows, so a new gain is one row in its
// law's file (laws/<name>.hpp), and a gain without a row does not compile (law_registry.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "fsmc/core/enum_names.hpp"
#include "fsmc/core/sliding_surface.hpp"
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

//! How the tuner steps through a gain's box: by difference, or by ratio (scale factors).
enum class ParameterScale { linear, log };

template <>
struct EnumNames<ParameterScale> {
  using S = ParameterScale;
  static constexpr std::array<EnumWord<S>, 2> words{{{S::linear, "linear"}, {S::log, "log"}}};
};

//! The box the tuner searches one gain in by default (by its name in the law's fields), for the
//! paper's servo (b0 ~ 3007 rad/s^3/V, h = 1 ms); a user with another plant narrows or widens it
//! with --param.
struct GainBox {
  std::string_view name;
  double lower;
  double upper;
  ParameterScale scale;
  double domain_max = 1e300;  //!< where the search must stop short of what the law accepts
};

// The sliding dynamics s^2 + c1 s + c0; the hand-picked 1e4, 200 is a double root at -100 rad/s.
// The boxes span roots from ~1 rad/s to beyond what a 1 kHz loop can follow (c1 up to 2000), so
// both the sluggish and the divergent ends are in them: the objective must cope.
inline constexpr GainBox c0_box{"c0", 1e2, 1e6, ParameterScale::log};
inline constexpr GainBox c1_box{"c1", 10.0, 2000.0, ParameterScale::log};
// -k S gives dS/dt = -b0 k S, a discrete-time pole at 1 - b0 k h; it leaves the unit circle near
// k = 2 / (b0 h) ~ 0.67, so [0, 1] includes the unstable end. Linear: 0 is meaningful.
inline constexpr GainBox k_box{"k", 0.0, 1.0, ParameterScale::linear};
// The switching margin on top of D / b0 ~ 0.67 V; linear from 0.
inline constexpr GainBox epsilon_box{"epsilon", 0.0, 1.0, ParameterScale::linear};

//! A second entry of a law in the study, tuned another way (the study says how): "fuzzy_paper".
struct StudyVariant {
  std::string_view name;
  std::string_view colour;  //!< in every figure
};

}  // namespace fsmc
