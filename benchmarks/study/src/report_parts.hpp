// Internal to fsmc::study: the two documents write_study() writes, built from a result.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fsmc/study/study.hpp"
#include "fsmc/study/verdict.hpp"

namespace fsmc::study::detail {

//! A figure of the report: its file (relative to the output folder) and a one-line caption.
struct FigureEntry {
  std::string file;
  std::string caption;
};

//! results.json: the plant, the gains and tuning of every controller, every metric of every run,
//! the summaries, the Pareto fronts and the verdict.
[[nodiscard]] nlohmann::json results_json(const StudyResult& result, const std::vector<ClaimCheck>& claims);

//! report.md: the plant, the gains, the tables, the verdict and the figures with their captions.
[[nodiscard]] std::string report_markdown(const StudyResult& result, const std::vector<ClaimCheck>& claims,
                                          const std::vector<FigureEntry>& figures);

}  // namespace fsmc::study::detail
