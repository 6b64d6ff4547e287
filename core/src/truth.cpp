#include "fsmc/core/truth.hpp"

#include <array>

namespace fsmc {

namespace {
constexpr std::array<TruthKind, 3> all_truth_kinds{TruthKind::reduced, TruthKind::motor, TruthKind::mechanism};
}

std::string_view to_string(TruthKind kind) noexcept {
  switch (kind) {
    case TruthKind::reduced: return "reduced";
    case TruthKind::motor: return "motor";
    case TruthKind::mechanism: return "mechanism";
  }
  return "unknown";
}

TruthKind parse_truth_kind(std::string_view text, const std::string& field) {
  for (TruthKind kind : all_truth_kinds)
    if (to_string(kind) == text) return kind;
  throw InputError(field + ": expected reduced, motor or mechanism, got '" + std::string(text) + "'");
}

}  // namespace fsmc
