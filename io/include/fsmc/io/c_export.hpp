// A tuned controller as self-contained C99 source for a drive's microcontroller
// (`fuzzysmc export --format c`). For a prefix NAME it writes
//   NAME.h          the state struct, NAME_init() and NAME_step(state, x, reference) -> u, and a
//                   comment naming the law, its gains, the model, the sample time and the version;
//   NAME.c          the law, from its equations (sliding_mode.hpp, super_twisting.hpp, pid.hpp)
//                   with the gains and the model as constants: no allocation, no I/O, and from
//                   libm only sqrt (super-twisting); the fuzzy law's centroid in the closed form
//                   of fuzzy_diagonal.hpp;
//   NAME_check.c    a program that replays NAME_vectors.txt through NAME_step and checks u;
//   NAME_vectors.txt  inputs and the u of the C++ controller (the reference), in runs that start
//                   from NAME_init so that the integrators of super-twisting and PID are checked too.
// The arithmetic is double or float throughout (--precision); the vectors are always the double
// C++ law, and the check allows 1e-12 (double) or 1e-5 (float) of the size of the terms u is
// summed from (`scale` in the vectors: a sum's rounding error is relative to its terms, not to
// the sum, which may cancel to near 0).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fsmc/core/scenario.hpp"

namespace fsmc::io {

enum class CPrecision { double_precision, single_precision };

}  // namespace fsmc::io

//! As `export --precision` names them: the C type.
template <>
struct fsmc::EnumNames<fsmc::io::CPrecision> {
  using P = fsmc::io::CPrecision;
  static constexpr std::array<EnumWord<P>, 2> words{{{P::double_precision, "double"}, {P::single_precision, "float"}}};
};

namespace fsmc::io {

struct CControllerSpec {
  std::string name;  //!< prefix of the files and of every symbol: a C identifier
  ControllerKind kind = ControllerKind::fuzzy;
  ControllerGains gains;           //!< only gains of `kind` are used
  ThirdOrderPlant model;           //!< what the controller believes the plant is
  double sample_time_s = 1e-3;     //!< the period step() is called at
  double u_max_v = 10.0;           //!< the actuator limit (anti-windup); +inf for none
  CPrecision precision = CPrecision::double_precision;
  std::string provenance;          //!< who wrote it, from what: the header's first lines
  std::string version;             //!< fuzzysmc's version, named in every file
};

struct CExport {
  std::string header;   //!< NAME.h
  std::string source;   //!< NAME.c
  std::string check;    //!< NAME_check.c
  std::string vectors;  //!< NAME_vectors.txt
};

//! The tolerance NAME_check.c applies, relative to each vector's scale.
[[nodiscard]] double c_check_tolerance(CPrecision precision) noexcept;

//! The four texts. Validates the spec: the name a C identifier (letters, digits, '_', starting
//! with a letter, at most 40 characters), the gains of `kind`, the model, the sample time
//! (finite, > 0) and the limit (> 0, or +inf); InputError naming the field otherwise.
//! `vectors` random inputs (>= 1) in runs of 16 steps from init, from `seed`.
[[nodiscard]] CExport export_c(const CControllerSpec& spec, std::size_t vectors = 10000, std::uint64_t seed = 1);

}  // namespace fsmc::io
