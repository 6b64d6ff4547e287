// The figure of `fuzzysmc tune --pareto`: every evaluation, the non-dominated ones, each chatter
// weight's optimum and the starting gains, tracking error against chattering, both relative to
// the start.
#pragma once

#include <string>

#include "fsmc/tuning/pareto.hpp"

namespace fsmc::cli {

//! pareto.png as bytes (drawn in a private temporary folder, so that only the caller's staged
//! output writes into the output folder). The caller required gnuplot before the sweep
//! (io::require_gnuplot).
[[nodiscard]] std::string pareto_png(const tuning::ParetoResult& result, const std::string& title);

}  // namespace fsmc::cli
