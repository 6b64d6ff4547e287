// Every law's gains as rows reached from ControllerGains (law_registry.hpp): what a reader, a
// writer or the tuner walks over without knowing which law it handles. Each law describes its
// own gains (laws/<name>.hpp, with gain_field.hpp's rows); these tables put its surface's rows
// (c0, c1) first when it has one.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <utility>

#include "fsmc/core/gain_field.hpp"
#include "fsmc/core/law_registry.hpp"

namespace fsmc {

//! One gain of a controller kind, reached from ControllerGains.
struct ControllerGainField {
  std::string_view name;
  std::string_view unit;
  GainRule rule;
  bool in_surface;                     //!< under the kind's `surface:` (c0, c1)
  double& (*value)(ControllerGains&);  //!< where it lives
};

namespace detail {

template <ControllerKind K, std::size_t I>
double& surface_gain(ControllerGains& g) noexcept {
  return gains_of<K>(g).surface.*(surface_fields[I].member);
}

template <ControllerKind K, std::size_t I>
double& own_gain(ControllerGains& g) noexcept {
  return gains_of<K>(g).*(Law<K>::fields[I].member);
}

template <ControllerKind K, std::size_t... S, std::size_t... F>
constexpr auto controller_gain_fields(std::index_sequence<S...>, std::index_sequence<F...>) {
  return std::array<ControllerGainField, sizeof...(S) + sizeof...(F)>{{
      ControllerGainField{surface_fields[S].name, surface_fields[S].unit, surface_fields[S].rule, true,
                          &surface_gain<K, S>}...,
      ControllerGainField{Law<K>::fields[F].name, Law<K>::fields[F].unit, Law<K>::fields[F].rule, false,
                          &own_gain<K, F>}...,
  }};
}

}  // namespace detail

//! Every gain of law K: its surface's first (c0, c1), then its own, in the order of the files.
template <ControllerKind K>
inline constexpr auto law_gain_fields = detail::controller_gain_fields<K>(
    std::make_index_sequence<has_surface<K> ? surface_fields.size() : 0>{},
    std::make_index_sequence<Law<K>::fields.size()>{});

//! The same for a kind known at run time.
[[nodiscard]] constexpr std::span<const ControllerGainField> controller_gain_fields(ControllerKind kind) noexcept {
  return visit_law(kind, []<ControllerKind K>(LawTag<K>) { return std::span<const ControllerGainField>(law_gain_fields<K>); });
}

}  // namespace fsmc
