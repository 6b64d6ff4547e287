// What `fuzzysmc tune` writes to result.json: everything a tuning used and found (parameters with
// their boxes, the objective and search options, the start and best evaluations case by case,
// the NLopt stages), so that a run can be read, compared and repeated without its log.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fsmc/tuning/tuner.hpp"

namespace fsmc::cli {

//! The result, with the names of the cases it was tuned on (in the order of its evaluations).
[[nodiscard]] nlohmann::json tuning_result_json(const tuning::TuningResult& result,
                                                const std::vector<std::string>& case_names);

}  // namespace fsmc::cli
