// Internal to fsmc::study: the two documents write_study() writes, built from a result.
#pragma once

#include <nlohmann/json.hpp>
#include <sstream>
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

//! Sections of report.md (report_evidence.cpp): 1. the plant identified on the truth; 5. the Monte
//! Carlo spread; 6. the comparison at matched chattering and the disturbance-sensitivity front;
//! 8. what was assumed.
void plant_section(std::ostringstream& md, const StudyResult& r);
void monte_carlo_section(std::ostringstream& md, const StudyResult& r);
void matched_section(std::ostringstream& md, const StudyResult& r);
void assumptions_section(std::ostringstream& md, const StudyResult& r);
//! "| a | b |\n|---|---|\n"
[[nodiscard]] std::string table_head(const std::vector<std::string>& columns);

//! results.json: the plant, the gains and tuning of every controller, every metric of every run,
//! the summaries, the Pareto fronts and the verdict.
[[nodiscard]] nlohmann::json results_json(const StudyResult& result, const std::vector<ClaimCheck>& claims);

//! report.md: the plant, the gains, the tables, the verdict and the figures with their captions.
[[nodiscard]] std::string report_markdown(const StudyResult& result, const std::vector<ClaimCheck>& claims,
                                          const std::vector<FigureEntry>& figures);

}  // namespace fsmc::study::detail
