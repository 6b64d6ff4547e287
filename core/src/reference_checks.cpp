#include "fsmc/core/reference_checks.hpp"

#include <cmath>
#include <string>

#include "fsmc/core/format_number.hpp"

namespace fsmc {

std::optional<std::string> beyond_the_actuator(const ReferenceTable& references, const ThirdOrderPlant& plant,
                                               double u_max_v, std::string_view axis_name) {
  if (!std::isfinite(u_max_v)) return std::nullopt;  // no limit
  for (std::size_t k = 0; k < references.time_s.size(); ++k) {
    for (std::size_t axis = 0; axis < references.legs.size(); ++axis) {
      const double u = std::abs(feedforward_v(plant, references.legs[axis][k]));
      if (!(u > u_max_v)) continue;
      // The first time it happens, and how much that axis asks at its worst.
      std::size_t worst = k;
      for (std::size_t j = k; j < references.time_s.size(); ++j)
        if (std::abs(feedforward_v(plant, references.legs[axis][j])) >
            std::abs(feedforward_v(plant, references.legs[axis][worst])))
          worst = j;
      return "motion: " + std::string(axis_name) + " " + std::to_string(axis + 1) + " needs |u| = " + format_number(u) +
             " V at t = " + format_number(references.time_s[k]) + " s (and up to " +
             format_number(std::abs(feedforward_v(plant, references.legs[axis][worst]))) + " V at t = " +
             format_number(references.time_s[worst]) +
             " s) to follow its reference (the plant's inverse), above simulation.u_max_v = " + format_number(u_max_v) +
             " V";
    }
  }
  return std::nullopt;
}

}  // namespace fsmc
