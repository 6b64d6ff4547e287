// What a control law is to the toolkit: Law<ControllerKind::name>, specialised in the law's own
// header laws/<name>.hpp. The kinds come from the registry's list (core/CMakeLists.txt's
// FSMC_LAWS, generated into law_list.hpp); law_registry.hpp puts the laws together. Each law says:
//
//   static constexpr std::string_view name;  // as in files, flags and figures: "classic"
//   using Gains = ...;                       // its gains; default member values are its defaults
//                                            // (a scenario that omits the law gets them)
//   static constexpr std::array<GainField<Gains>, N> fields;  // every gain beside the surface
//   static constexpr std::array<GainBox, M> boxes;            // the tuner's default boxes
//   static constexpr std::string_view colour;                 // in every figure
//   static constexpr std::string_view title;                  // in the study's prose: "boundary layer"
//   static constexpr bool u_jumps_with_s;  // u holds sgn(S), so it jumps where S changes sign
//   static constexpr std::array<StudyVariant, V> variants;    // more entries in the study
//   using Classes = std::tuple<...>;  // final controller classes the simulation devirtualises
//   static void validate(const Gains&, const std::string& field);
//   static std::unique_ptr<Controller> make(const Scenario&, const Gains&);
//   static CLawText c_text(const CLawWriter&, const Gains&);   // c_law_text.hpp
//   static double term_size(const Gains&, const TermSizeInput&, double& integral_bound);
#pragma once

#include <memory>
#include <string>

#include "fsmc/core/c_law_text.hpp"
#include "fsmc/core/controller.hpp"
#include "fsmc/core/gain_field.hpp"
#include "fsmc/core/law_list.hpp"

namespace fsmc {

struct Scenario;

enum class ControllerKind {
#define FSMC_KIND_VALUE(name) name,
  FSMC_LAWS(FSMC_KIND_VALUE)
#undef FSMC_KIND_VALUE
};

template <ControllerKind K>
struct Law;

}  // namespace fsmc
