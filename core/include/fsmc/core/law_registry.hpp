// Every registered law together (law.hpp says what a law is; core/CMakeLists.txt's FSMC_LAWS lists
// them): ControllerKind's words, ControllerGains, and the dispatch from a kind to its law, which is
// all that the scenario, the gains files, the tuner, the C export, the study and its figures use.
// None of them names a law: a new law is its own files and its word in the list.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include "fsmc/core/enum_names.hpp"
#include "fsmc/core/law.hpp"
#include "fsmc/core/law_headers.hpp"

namespace fsmc {

#define FSMC_LAW_NAME_CHECK(n)                \
  static_assert(Law<ControllerKind::n>::name == #n, \
                "Law<ControllerKind::" #n ">::name must be its word in core/CMakeLists.txt's FSMC_LAWS");
FSMC_LAWS(FSMC_LAW_NAME_CHECK)
#undef FSMC_LAW_NAME_CHECK

#define FSMC_LAW_ONE(n) +1
inline constexpr std::size_t law_count = 0 FSMC_LAWS(FSMC_LAW_ONE);
#undef FSMC_LAW_ONE

template <>
struct EnumNames<ControllerKind> {
#define FSMC_LAW_WORD(n) EnumWord<ControllerKind>{ControllerKind::n, Law<ControllerKind::n>::name},
  static constexpr std::array<EnumWord<ControllerKind>, law_count> words{{FSMC_LAWS(FSMC_LAW_WORD)}};
#undef FSMC_LAW_WORD
};

//! Every law, in the order files, tables and figures list them.
inline constexpr auto all_controller_kinds = enum_values<ControllerKind>();

template <ControllerKind K>
using LawGains = typename Law<K>::Gains;

//! The gains of every law, so that one file can carry them all; each starts at its law's defaults.
struct ControllerGains {
#define FSMC_LAW_GAINS(n) LawGains<ControllerKind::n> n;
  FSMC_LAWS(FSMC_LAW_GAINS)
#undef FSMC_LAW_GAINS
};

//! Where ControllerGains holds the gains of law K.
template <ControllerKind K>
[[nodiscard]] constexpr auto gains_member() noexcept {
#define FSMC_LAW_MEMBER(n) if constexpr (K == ControllerKind::n) return &ControllerGains::n; else
  FSMC_LAWS(FSMC_LAW_MEMBER) {}
#undef FSMC_LAW_MEMBER
}

template <ControllerKind K>
[[nodiscard]] constexpr LawGains<K>& gains_of(ControllerGains& gains) noexcept {
  return gains.*gains_member<K>();
}
template <ControllerKind K>
[[nodiscard]] constexpr const LawGains<K>& gains_of(const ControllerGains& gains) noexcept {
  return gains.*gains_member<K>();
}

//! The tag a visitor receives: `kind.value` is the law's kind, usable as a template argument.
template <ControllerKind K>
using LawTag = std::integral_constant<ControllerKind, K>;

//! f(LawTag<K>{}) for the law of `kind`.
template <class F>
constexpr decltype(auto) visit_law(ControllerKind kind, F&& f) {
  switch (kind) {
#define FSMC_LAW_CASE(n) \
  case ControllerKind::n: return std::forward<F>(f)(LawTag<ControllerKind::n>{});
    FSMC_LAWS(FSMC_LAW_CASE)
#undef FSMC_LAW_CASE
  }
  throw std::logic_error("visit_law: not a ControllerKind");
}

//! f(LawTag<K>{}) for every law, in the registry's order.
template <class F>
constexpr void for_each_law(F&& f) {
#define FSMC_LAW_CALL(n) f(LawTag<ControllerKind::n>{});
  FSMC_LAWS(FSMC_LAW_CALL)
#undef FSMC_LAW_CALL
}

//! Whether law K's gains have a sliding surface (`surface: {c0, c1}`).
template <ControllerKind K>
inline constexpr bool has_surface = requires(const LawGains<K>& g) { g.surface; };

// Every member has its row: a law's gains are its surface (if any) and its fields, all doubles.
#define FSMC_LAW_ROWS(n)                                                                                   \
  static_assert(sizeof(LawGains<ControllerKind::n>) ==                                                     \
                    ((has_surface<ControllerKind::n> ? surface_fields.size() : 0) +                         \
                     Law<ControllerKind::n>::fields.size()) * sizeof(double),                              \
                "every gain of " #n " needs its row in Law<ControllerKind::" #n ">::fields");
FSMC_LAWS(FSMC_LAW_ROWS)
#undef FSMC_LAW_ROWS

//! Every final controller class a law makes, for the simulation's devirtualised loop.
#define FSMC_LAW_CLASSES(n) , std::declval<typename Law<ControllerKind::n>::Classes>()
using LawClasses = decltype(std::tuple_cat(std::tuple<>() FSMC_LAWS(FSMC_LAW_CLASSES)));
#undef FSMC_LAW_CLASSES

[[nodiscard]] constexpr std::string_view law_colour(ControllerKind kind) {
  return visit_law(kind, []<ControllerKind K>(LawTag<K>) { return Law<K>::colour; });
}

[[nodiscard]] constexpr std::string_view law_title(ControllerKind kind) {
  return visit_law(kind, []<ControllerKind K>(LawTag<K>) { return Law<K>::title; });
}

[[nodiscard]] constexpr bool u_jumps_with_s(ControllerKind kind) {
  return visit_law(kind, []<ControllerKind K>(LawTag<K>) { return Law<K>::u_jumps_with_s; });
}

[[nodiscard]] constexpr std::span<const StudyVariant> study_variants(ControllerKind kind) {
  return visit_law(kind, []<ControllerKind K>(LawTag<K>) { return std::span<const StudyVariant>(Law<K>::variants); });
}

//! The gains of law `kind` in `gains`, checked under `field`.<name> (controllers.fuzzy.k ...).
void validate_law_gains(ControllerKind kind, const ControllerGains& gains, const std::string& field = "controllers");

//! Every law's gains, each under `field`.<law>.
void validate(const ControllerGains& gains, const std::string& field = "controllers");

}  // namespace fsmc
