#include "fsmc/core/law_registry.hpp"

namespace fsmc {

void validate_law_gains(ControllerKind kind, const ControllerGains& gains, const std::string& field) {
  visit_law(kind, [&]<ControllerKind K>(LawTag<K>) {
    validate(gains_of<K>(gains), field + "." + std::string(Law<K>::name));
  });
}

void validate(const ControllerGains& gains, const std::string& field) {
  for (const ControllerKind kind : all_controller_kinds) validate_law_gains(kind, gains, field);
}

}  // namespace fsmc
