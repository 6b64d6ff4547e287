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

using detail::require;
using detail::number;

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

void validate(const SearchOptions& o) {
  require(o.global_algorithm == Algorithm::none || is_global(o.global_algorithm),
          "the global algorithm must be a global one (crs2_lm, direct_l, isres, esch) or none, got " +
              std::string(to_string(o.global_algorithm)));
  require(o.local_algorithm == Algorithm::none || !is_global(o.local_algorithm),
          "the local algorithm must be a local one (bobyqa, sbplx, neldermead, cobyla) or none, got " +
              std::string(to_string(o.local_algorithm)));
  require(o.max_evaluations >= 1, "the evaluation budget must be >= 1, got " + std::to_string(o.max_evaluations));
  require(o.global_share >= 0.0 && o.global_share <= 1.0,
          "the global share must be in [0, 1], got " + number(o.global_share));
  require(o.max_time_s > 0.0, "the time budget must be > 0 s, got " + number(o.max_time_s));
  require(o.starts >= 1, "the number of local starts must be >= 1, got " + std::to_string(o.starts));
  require(o.population >= 0, "the population must be >= 0, got " + std::to_string(o.population));
  require(std::isfinite(o.x_tolerance) && o.x_tolerance >= 0.0, "the x tolerance must be finite and >= 0, got " + number(o.x_tolerance));
  require(std::isfinite(o.f_tolerance) && o.f_tolerance >= 0.0, "the f tolerance must be finite and >= 0, got " + number(o.f_tolerance));
  require(o.initial_step > 0.0 && o.initial_step <= 1.0, "the initial step must be in (0, 1], got " + number(o.initial_step));
  require(std::isfinite(o.constraint_tolerance) && o.constraint_tolerance >= 0.0,
          "the constraint tolerance must be finite and >= 0, got " + number(o.constraint_tolerance));
  require(std::isfinite(o.progress_interval_s) && o.progress_interval_s >= 0.0,
          "the progress interval must be finite and >= 0 s, got " + number(o.progress_interval_s));
}

}  // namespace fsmc::tuning
