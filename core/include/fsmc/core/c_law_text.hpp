// What a law writes of itself for the C99 export (io/c_export.hpp): its equation, its state, its
// constants and functions, and the body of its step; the export writes the frame every law shares
// (the header, init, the check program and the vectors). Each law's text is in its own file
// (laws/<name>.cpp), from its equation, with the operations in the order the C++ law does them,
// so that the double version agrees with it to a few units of rounding.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fsmc/core/controller.hpp"
#include "fsmc/core/plant.hpp"
#include "fsmc/core/sliding_surface.hpp"

namespace fsmc {

//! What a law's C text is written with: the literals of the chosen precision, the model, the
//! sample time and the actuator limit, and the pieces every sliding law shares.
class CLawWriter {
public:
  CLawWriter(bool single_precision, const ThirdOrderPlant& model, double sample_time_s, double u_max_v)
      : single_(single_precision), model_(model), sample_time_s_(sample_time_s), u_max_v_(u_max_v) {}

  [[nodiscard]] bool single() const noexcept { return single_; }
  [[nodiscard]] bool has_limit() const noexcept;
  [[nodiscard]] const ThirdOrderPlant& model() const noexcept { return model_; }
  [[nodiscard]] double sample_time_s() const noexcept { return sample_time_s_; }
  [[nodiscard]] double u_max_v() const noexcept { return u_max_v_; }

  //! A C floating literal in the chosen precision, the shortest text that reads back to the same
  //! value: "0.25", "3.0", "1e+06"; "0.1f" in float (rounded once).
  [[nodiscard]] std::string literal(double value) const;
  //! "static const real NAME = value;  /* comment */".
  [[nodiscard]] std::string constant(std::string_view name, double value, std::string_view comment) const;
  //! C0, C1 and the model's A0 ... B0 as constants, sgn() when asked, sliding_surface(e) and
  //! equivalent_control(x, r, e): what every sliding law's step calls.
  [[nodiscard]] std::string sliding_functions(const SlidingSurface& surface, bool with_sgn) const;
  //! The opening of a sliding law's step: e = x - reference, as real e[3].
  [[nodiscard]] static std::string tracking_errors();

private:
  bool single_;
  ThirdOrderPlant model_;
  double sample_time_s_;
  double u_max_v_;
};

//! One member of NAME_state; NAME_init sets each to 0.
struct CStateMember {
  std::string_view name;
  std::string_view comment;
};

//! A law as C, beside the frame the export shares.
struct CLawText {
  std::string equation;             //!< "u = ...   (classic sliding mode)", for the header's comment
  std::vector<CStateMember> state;  //!< NAME_state's members, in order
  bool integrates = false;          //!< holds an integrator (which assumes exactly the sample time)
  bool needs_sqrt = false;          //!< calls sqrt / sqrtf (libm)
  std::string definitions;          //!< constants and functions, before NAME_init
  std::string step;                 //!< NAME_step's body, inside its braces
};

//! What a law's share of the check's tolerance is computed from: the size of the terms u is
//! summed from (a sum's rounding error is relative to its terms, not to the sum, which may
//! cancel to near 0).
struct TermSizeInput {
  const ControlInput& input;
  const ThirdOrderPlant& model;
  double sample_time_s;
  double u_max_v;
};

//! |e''| + |c1 e'| + |c0 e|: the size of S's terms.
[[nodiscard]] double surface_terms_size(const TermSizeInput& in, const SlidingSurface& surface) noexcept;
//! The size of u_eq's terms (its numerator's, over |b0|).
[[nodiscard]] double equivalent_control_size(const TermSizeInput& in, const SlidingSurface& surface) noexcept;

}  // namespace fsmc
