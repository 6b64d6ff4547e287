// Internal: the NLopt algorithm behind each of ours, and what it can do.
#pragma once

#include <nlopt.hpp>

#include <array>

#include "fsmc/tuning/search.hpp"

namespace fsmc::tuning::detail {

struct AlgorithmInfo {
  Algorithm algorithm;  //!< its words: EnumNames<Algorithm> (search.hpp)
  nlopt::algorithm nlopt;
  bool global;
  bool constraints;
};

inline constexpr std::array<AlgorithmInfo, 9> algorithms{{
    {Algorithm::none, nlopt::NUM_ALGORITHMS, false, false},
    {Algorithm::crs2_lm, nlopt::GN_CRS2_LM, true, false},
    {Algorithm::direct_l, nlopt::GN_DIRECT_L, true, false},
    {Algorithm::isres, nlopt::GN_ISRES, true, true},
    {Algorithm::esch, nlopt::GN_ESCH, true, false},
    {Algorithm::bobyqa, nlopt::LN_BOBYQA, false, false},
    {Algorithm::sbplx, nlopt::LN_SBPLX, false, false},
    {Algorithm::neldermead, nlopt::LN_NELDERMEAD, false, false},
    {Algorithm::cobyla, nlopt::LN_COBYLA, false, true},
}};

inline const AlgorithmInfo& info(Algorithm a) {
  for (const AlgorithmInfo& i : algorithms)
    if (i.algorithm == a) return i;
  return algorithms.front();
}

}  // namespace fsmc::tuning::detail
