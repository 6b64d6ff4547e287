// Names, kinds, ordering and validation of the search's options (search.hpp); the search itself
// is in search.cpp.
#include "fsmc/tuning/search.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "algorithm_table.hpp"
#include "fsmc/core/errors.hpp"
#include "messages.hpp"

namespace fsmc::tuning {

namespace {

using detail::info;

}  // namespace

bool is_global(Algorithm algorithm) noexcept { return info(algorithm).global; }
bool takes_constraints(Algorithm algorithm) noexcept { return info(algorithm).constraints; }

bool better(const SearchValue& a, const SearchValue& b) noexcept {
  auto violation = [](const SearchValue& v) {
    double worst = 0.0;
    for (double g : v.constraints) worst = std::max(worst, g);
    return worst;
  };
  if (a.feasible != b.feasible) return a.feasible;
  if (a.feasible) return a.cost < b.cost;
  const double va = violation(a), vb = violation(b);
  return va < vb || (va == vb && a.cost < b.cost);
}

void validate(const SearchOptions& o, FieldNames names) {
  validate_options(o, search_option_fields, names);
  // The stages' kinds, which no one field's rule can say.
  const auto& global = option_field(search_option_fields, "global_algorithm");
  const auto& local = option_field(search_option_fields, "local_algorithm");
  if (o.global_algorithm != Algorithm::none && !is_global(o.global_algorithm))
    throw InputError(field_name(global, names, "") + " must be a global algorithm (crs2_lm, direct_l, isres, esch) or "
                     "none, got " + std::string(to_string(o.global_algorithm)), field_name(global, names, ""));
  if (o.local_algorithm != Algorithm::none && is_global(o.local_algorithm))
    throw InputError(field_name(local, names, "") + " must be a local algorithm (bobyqa, sbplx, neldermead, cobyla) or "
                     "none, got " + std::string(to_string(o.local_algorithm)), field_name(local, names, ""));
}

}  // namespace fsmc::tuning
