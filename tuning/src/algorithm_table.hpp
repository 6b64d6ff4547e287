// Internal: the NLopt algorithm behind each of ours, and what it can do.
#pragma once

#include <nlopt.hpp>

#include <array>
#include <string_view>

#include "fsmc/tuning/search.hpp"

namespace fsmc::tuning::detail {

struct AlgorithmInfo {
  Algorithm algorithm;
  std::string_view name;
  std::string_view nlopt_name;
  nlopt::algorithm nlopt;
  bool global;
  bool constraints;
};

inline constexpr std::array<AlgorithmInfo, 9> algorithms{{
    {Algorithm::none, "none", "none", nlopt::NUM_ALGORITHMS, false, false},
    {Algorithm::crs2_lm, "crs2_lm", "GN_CRS2_LM", nlopt::GN_CRS2_LM, true, false},
    {Algorithm::direct_l, "direct_l", "GN_DIRECT_L", nlopt::GN_DIRECT_L, true, false},
    {Algorithm::isres, "isres", "GN_ISRES", nlopt::GN_ISRES, true, true},
    {Algorithm::esch, "esch", "GN_ESCH", nlopt::GN_ESCH, true, false},
    {Algorithm::bobyqa, "bobyqa", "LN_BOBYQA", nlopt::LN_BOBYQA, false, false},
    {Algorithm::sbplx, "sbplx", "LN_SBPLX", nlopt::LN_SBPLX, false, false},
    {Algorithm::neldermead, "neldermead", "LN_NELDERMEAD", nlopt::LN_NELDERMEAD, false, false},
    {Algorithm::cobyla, "cobyla", "LN_COBYLA", nlopt::LN_COBYLA, false, true},
}};

inline const AlgorithmInfo& info(Algorithm a) {
  for (const AlgorithmInfo& i : algorithms)
    if (i.algorithm == a) return i;
  return algorithms.front();
}

}  // namespace fsmc::tuning::detail
