// Every registered mechanism kind together (mechanism.hpp says what a kind is; core/CMakeLists.txt's
// FSMC_MECHANISMS lists them): MechanismKind's words, MechanismSpec (the parameters of one kind, as
// a scenario holds them) and the mechanism it makes. No other code names a kind to dispatch on it.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <utility>
#include <variant>

#include "fsmc/core/enum_names.hpp"
#include "fsmc/core/mechanism.hpp"
#include "fsmc/core/mechanism_headers.hpp"

namespace fsmc {

#define FSMC_MECHANISM_NAME_CHECK(n)                                    \
  static_assert(MechanismSpecOf<MechanismKind::n>::name == #n,          \
                "MechanismSpecOf<MechanismKind::" #n ">::name must be its word in core/CMakeLists.txt's FSMC_MECHANISMS");
FSMC_MECHANISMS(FSMC_MECHANISM_NAME_CHECK)
#undef FSMC_MECHANISM_NAME_CHECK

#define FSMC_MECHANISM_ONE(n) +1
inline constexpr std::size_t mechanism_count = 0 FSMC_MECHANISMS(FSMC_MECHANISM_ONE);
#undef FSMC_MECHANISM_ONE

template <>
struct EnumNames<MechanismKind> {
#define FSMC_MECHANISM_WORD(n) EnumWord<MechanismKind>{MechanismKind::n, MechanismSpecOf<MechanismKind::n>::name},
  static constexpr std::array<EnumWord<MechanismKind>, mechanism_count> words{{FSMC_MECHANISMS(FSMC_MECHANISM_WORD)}};
#undef FSMC_MECHANISM_WORD
};

inline constexpr auto all_mechanism_kinds = enum_values<MechanismKind>();

namespace detail {
template <std::size_t... I>
std::variant<MechanismSpecOf<static_cast<MechanismKind>(I)>...> mechanism_spec_variant(std::index_sequence<I...>);
}  // namespace detail

//! One kind's parameters; alternative i is the kind of value i (the first, the default, is the
//! first kind of the list: the paper's robot).
using MechanismSpec = decltype(detail::mechanism_spec_variant(std::make_index_sequence<mechanism_count>{}));

namespace detail {
template <std::size_t... I>
constexpr std::array<MechanismSpec (*)(), sizeof...(I)> default_spec_makers(std::index_sequence<I...>) {
  return {+[]() -> MechanismSpec { return std::variant_alternative_t<I, MechanismSpec>{}; }...};
}
}  // namespace detail

//! The default parameters of `kind` (a scenario's section then sets its own).
[[nodiscard]] inline MechanismSpec default_spec(MechanismKind kind) {
  static constexpr auto makers = detail::default_spec_makers(std::make_index_sequence<mechanism_count>{});
  return makers[static_cast<std::size_t>(kind)]();
}

[[nodiscard]] constexpr MechanismKind kind_of(const MechanismSpec& spec) noexcept {
  return static_cast<MechanismKind>(spec.index());
}

//! How many servo axes the parameters give.
[[nodiscard]] inline std::size_t axes_of(const MechanismSpec& spec) {
  return std::visit([](const auto& s) { return s.axes(); }, spec);
}

//! The mechanism of the parameters (validated: InputError naming mechanism.<key>).
[[nodiscard]] inline std::shared_ptr<const Mechanism> make_mechanism(const MechanismSpec& spec) {
  return std::visit([](const auto& s) { return s.make(); }, spec);
}

}  // namespace fsmc
