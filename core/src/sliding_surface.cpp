#include "fsmc/core/sliding_surface.hpp"

#include "fsmc/core/validation.hpp"

namespace fsmc {

void validate(const SlidingSurface& surface, const std::string& field) {
  // c0, c1 > 0 is exactly the Hurwitz condition for s^2 + c1 s + c0.
  detail::require_positive(surface.c0, field + ".c0");
  detail::require_positive(surface.c1, field + ".c1");
}

}  // namespace fsmc
