// Shared by the writers' tests (test_results_json.cpp, test_report_markdown.cpp,
// test_write_study.cpp): one quick study of the paper's robot, run once per test process, and
// what the tests check the writers against, derived here and not taken from the writers:
// the summary of a run from its Metrics (summarise, tested on its own), the fields' JSON keys and
// report headings as the files promise them, and printf formatting of the report's numbers.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "fsmc/core/metrics.hpp"
#include "fsmc/study/study.hpp"
#include "fsmc/study/summary.hpp"

namespace fsmc::study::test {

//! The paper's scenario through the quick study, with a small tuning budget; run on first use and
//! kept for the process, so that every test of a run shares one result (under ctest, where each
//! test is a process of its own, each runs it once).
inline const StudyResult& quick_study() {
  static const StudyResult result = [] {
    StudyOptions options{.quick = true};
    options.tuning_evaluations = 20;
    return run_study(Scenario::paper(), options);
  }();
  return result;
}

//! One summary column: its results.json key, its report heading and its member, in the report's
//! column order; written out here as results.json and report.md promise them.
struct ExpectedField {
  const char* key;
  const char* heading;
  double RunSummary::*value;
};

inline const std::vector<ExpectedField>& expected_fields() {
  static const std::vector<ExpectedField> fields = {
      {"joint_iae_rad_s", "iae (rad s)", &RunSummary::joint_iae},
      {"joint_rms_rad", "rms (rad)", &RunSummary::joint_rms},
      {"joint_max_abs_error_rad", "max abs e (rad)", &RunSummary::joint_max},
      {"task_iae_mm_s", "task iae (mm s)", &RunSummary::task_iae},
      {"task_rms_mm", "task rms (mm)", &RunSummary::task_rms},
      {"task_max_abs_error_mm", "task max (mm)", &RunSummary::task_max},
      {"chattering_v_s", "chattering (V/s)", &RunSummary::chattering},
      {"energy_v2_s", "energy (V^2 s)", &RunSummary::energy},
      {"peak_u_v", "peak abs u (V)", &RunSummary::peak_u},
      {"saturated_fraction", "saturated (fraction)", &RunSummary::saturated_fraction},
      {"leg_mismatch_mm", "legs apart (mm)", &RunSummary::leg_mismatch},
      {"internal_torque_rms_n_m", "internal torque (N m)", &RunSummary::internal_torque},
      {"internal_joule_j", "its copper loss (J)", &RunSummary::internal_joule},
  };
  return fields;
}

//! A run's summary as the study computes it (summarise, whose combination of the legs
//! test_verdict.cpp checks against hand-worked values): what the writers must print unchanged.
inline RunSummary expected_summary(const Metrics& m) { return summarise(m); }

//! `x` through a printf format, "n/a" for NaN: the report's stated way to print a number.
inline std::string formatted(double x, const char* format = "%.4g") {
  if (std::isnan(x)) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, x);
  return buffer;
}

//! The lines of `text` (without their line breaks).
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

//! The text of `text` from the line `heading` (included) to the next line that starts with
//! `next_prefix` (excluded) or the end; empty when there is no such heading.
inline std::string section_of(const std::string& text, const std::string& heading, const std::string& next_prefix) {
  const std::size_t start = text.find("\n" + heading + "\n");
  if (start == std::string::npos) return {};
  const std::size_t end = text.find("\n" + next_prefix, start + heading.size() + 1);
  return text.substr(start + 1, end == std::string::npos ? std::string::npos : end + 1 - (start + 1));
}

//! The table lines ("|..."), in order, of a section.
inline std::vector<std::string> table_lines_of(const std::string& section) {
  std::vector<std::string> rows;
  for (const std::string& line : lines_of(section))
    if (!line.empty() && line.front() == '|') rows.push_back(line);
  return rows;
}

}  // namespace fsmc::study::test
