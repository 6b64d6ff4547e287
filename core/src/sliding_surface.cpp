#include "fsmc/core/sliding_surface.hpp"

#include "fsmc/core/gain_fields.hpp"

namespace fsmc {

void validate(const SlidingSurface& surface, const std::string& field) {
  // c0, c1 > 0 is exactly the Hurwitz condition for s^2 + c1 s + c0.
  validate_fields(surface, surface_fields, field);
}

}  // namespace fsmc
