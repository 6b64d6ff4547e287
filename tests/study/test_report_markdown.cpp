// report.md as detail::report_markdown() builds it, checked against the StudyResult, the
// ClaimChecks and the figure entries it is given: its section headings in order; a table row per
// controller (and per case) holding the numbers of the struct, summarised as summary.hpp defines
// it and printed in the writer's stated formats (printf "%.4g", changes "%+.0f %", ratios "%.3g",
// reproduced here with snprintf); the plant, gains, Monte Carlo and verdict tables likewise; each
// figure's caption and file; and a diverged run printed across its row.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "fsmc/study/study.hpp"
#include "fsmc/study/verdict.hpp"
#include "quick_study.hpp"
#include "report_parts.hpp"

namespace fsmc::study {
namespace {

using ::testing::ElementsAreArray;
using ::testing::HasSubstr;
using ::testing::Not;
using test::formatted;
using test::quick_study;
using test::section_of;
using test::table_lines_of;

std::string report_of(const StudyResult& r, const std::vector<detail::FigureEntry>& figures = {}) {
  return detail::report_markdown(r, check_claims(r), figures);
}

//! "| a | b |" and "|---|---|" for these columns.
std::vector<std::string> head_lines(const std::vector<std::string>& columns) {
  std::string head = "|", rule = "|";
  for (const std::string& c : columns) {
    head += " " + c + " |";
    rule += "---|";
  }
  return {head, rule};
}

std::vector<std::string> metric_columns() {
  std::vector<std::string> columns = {"controller"};
  for (const test::ExpectedField& f : test::expected_fields()) columns.emplace_back(f.heading);
  return columns;
}

//! A metric table's row of `run`: each summary field "%.4g", with "(%+.0f %)" its change from a
//! nominal value that is not 0; a diverged run says when across the row.
std::string metric_row(const std::string& name, const ControllerRun& run, const std::optional<RunSummary>& nominal) {
  std::string row = "| " + name + " |";
  if (run.failure) {
    row += " diverged at t = " + formatted(run.failure->time_s, "%.3g") + " s" +
           (run.failure->leg > 0 ? " (leg " + std::to_string(run.failure->leg) + ")" : std::string(" (legs apart)")) + " |";
    for (std::size_t i = 1; i < test::expected_fields().size(); ++i) row += " - |";
    return row;
  }
  const RunSummary s = test::expected_summary(run.metrics);
  for (const test::ExpectedField& f : test::expected_fields()) {
    const double v = s.*f.value;
    const double n = nominal ? (*nominal).*f.value : 0.0;
    row += " " + formatted(v);
    if (n != 0.0) row += " (" + formatted(100.0 * (v / n - 1.0), "%+.0f") + " %)";
    row += " |";
  }
  return row;
}

std::optional<RunSummary> nominal_of(const ControllerStudy& c) {
  if (c.runs.front().failure) return std::nullopt;
  return test::expected_summary(c.runs.front().metrics);
}

TEST(ReportMarkdown, HasEverySectionHeadingInOrder) {
  const StudyResult& r = quick_study();
  const std::string md = report_of(r);
  const bool any_front_point = std::any_of(r.controllers.begin(), r.controllers.end(), [](const ControllerStudy& c) {
    return std::any_of(c.held_out_front.begin(), c.held_out_front.end(),
                       [](const HeldOutPoint& p) { return !p.diverged && p.chattering > 0.0 && p.iae > 0.0; });
  });
  ASSERT_TRUE(any_front_point) << "the quick study has held-out fronts, so the matched comparison has levels";
  ASSERT_FALSE(r.monte_carlo_cases.empty());
  const std::vector<std::string> expected = {
      "# Classic vs fuzzy sliding-mode control of the paper's parallel robot",
      "## 1. The plant, identified on the truth",
      "## 2. The gains",
      "## 3. The paper case, on the truth",
      "## 4. Robustness, on cases the tuner never saw",
      "## 5. Monte Carlo: " + std::to_string(r.monte_carlo_cases.size()) + " drawn truths",
      "## 6. At matched chattering",
      "## 7. Verdict",
      "## 8. What was assumed",
      "## 9. Figures"};
  std::vector<std::string> headings;
  for (const std::string& line : test::lines_of(md))
    if (line.starts_with("# ") || line.starts_with("## ")) headings.push_back(line);
  EXPECT_THAT(headings, ElementsAreArray(expected));
  EXPECT_TRUE(md.starts_with(expected.front() + "\n\nScenario `" + r.scenario.name + "`"));
  std::string controllers;
  for (const ControllerStudy& c : r.controllers) controllers += (controllers.empty() ? "" : ", ") + c.name;
  EXPECT_THAT(md, HasSubstr("Controllers: " + controllers + ". "));
}

TEST(ReportMarkdown, NominalTableHasARowPerControllerWithTheResultsNumbersInTheStatedFormat) {
  const StudyResult& r = quick_study();
  const std::string section = section_of(report_of(r), "## 3. The paper case, on the truth", "## ");
  ASSERT_FALSE(section.empty());
  std::vector<std::string> expected = head_lines(metric_columns());
  for (const ControllerStudy& c : r.controllers) expected.push_back(metric_row(c.name, c.runs.front(), std::nullopt));
  EXPECT_THAT(table_lines_of(section), ElementsAreArray(expected));
}

TEST(ReportMarkdown, EachRobustnessCaseTableHasEveryControllersNumbersAndTheirChangeFromNominal) {
  const StudyResult& r = quick_study();
  const std::string md = report_of(r);
  for (std::size_t k = 1; k < r.cases.size(); ++k) {
    const std::string section = section_of(md, "### " + r.cases[k].name + ": every metric, and its change from nominal", "#");
    ASSERT_FALSE(section.empty()) << r.cases[k].name;
    std::vector<std::string> expected = head_lines(metric_columns());
    for (const ControllerStudy& c : r.controllers) expected.push_back(metric_row(c.name, c.runs[k], nominal_of(c)));
    EXPECT_THAT(table_lines_of(section), ElementsAreArray(expected)) << r.cases[k].name;
  }
  EXPECT_THAT(md, Not(HasSubstr("### " + r.cases.front().name + ": every metric"))) << "nominal is section 3's table";
}

TEST(ReportMarkdown, RelativeMaxErrorTableHasARowPerCaseAndAColumnPerController) {
  const StudyResult& r = quick_study();
  const std::string section = section_of(report_of(r), "### max |e| relative to the nominal case", "#");
  ASSERT_FALSE(section.empty());
  std::vector<std::string> columns = {"case"};
  for (const ControllerStudy& c : r.controllers) columns.push_back(c.name);
  std::vector<std::string> expected = head_lines(columns);
  for (std::size_t k = 0; k < r.cases.size(); ++k) {
    std::string row = "| " + r.cases[k].name + " |";
    for (const ControllerStudy& c : r.controllers) {
      const std::optional<RunSummary> nominal = nominal_of(c);
      row += " " + (c.runs[k].failure ? std::string("diverged")
                    : !nominal        ? std::string("-")
                                      : formatted(test::expected_summary(c.runs[k].metrics).joint_max / nominal->joint_max, "%.3g")) +
             " |";
    }
    expected.push_back(row);
  }
  EXPECT_THAT(table_lines_of(section), ElementsAreArray(expected));
}

TEST(ReportMarkdown, GainsTableHasARowPerControllerWithItsSourceTuningCostsAndParameters) {
  const StudyResult& r = quick_study();
  const std::string section = section_of(report_of(r), "## 2. The gains", "## ");
  ASSERT_FALSE(section.empty());
  std::vector<std::string> expected =
      head_lines({"controller", "source", "evaluations", "cost at start", "cost tuned", "parameters"});
  for (const ControllerStudy& c : r.controllers) {
    ASSERT_TRUE(c.tuning) << c.name << ": the quick study tunes every controller";
    std::string parameters;
    for (std::size_t i = 0; i < c.tuning->parameters.size(); ++i)
      parameters += (i ? ", " : "") + c.tuning->parameters[i].name + " = " + formatted(c.tuning->best_values[i]);
    expected.push_back("| " + c.name + " | " + c.gains_source + " | " + std::to_string(c.tuning->search_result.evaluations) +
                       " | " + formatted(c.tuning->start.cost) + " | " + formatted(c.tuning->best.cost) + " | " + parameters +
                       " |");
  }
  EXPECT_THAT(table_lines_of(section), ElementsAreArray(expected));
  for (const auto& [name, description] : r.tuning_cases) EXPECT_THAT(section, HasSubstr("- `" + name + "`: " + description + "\n"));
  ASSERT_TRUE(r.yardstick);
  EXPECT_THAT(section, HasSubstr("E_ref = " + formatted(r.yardstick->error) + " rad s and C_ref = " +
                                 formatted(r.yardstick->chattering) + " V/s"));
  EXPECT_THAT(section, HasSubstr("Budget: " + std::to_string(r.budget.tuning) + " evaluations per controller"));
}

TEST(ReportMarkdown, PlantTableHasEachFitsCoefficientsWithTheirStandardErrors) {
  const StudyResult& r = quick_study();
  const std::string section = section_of(report_of(r), "## 1. The plant, identified on the truth", "## ");
  ASSERT_FALSE(section.empty());
  const std::vector<std::string> rows = table_lines_of(section);
  ASSERT_FALSE(r.identification.fits.empty());
  for (const PlantFit& fit : r.identification.fits) {
    const std::string prefix = "| " + std::string(to_string(fit.experiment)) + " fit | ";
    const auto row = std::find_if(rows.begin(), rows.end(), [&](const std::string& line) { return line.starts_with(prefix); });
    ASSERT_NE(row, rows.end()) << prefix;
    ASSERT_TRUE(fit.result.converged()) << prefix;
    std::string expected = prefix;
    for (const char* name : {"a1", "a2", "b0"}) {
      const auto c = std::find_if(fit.result.coefficients.begin(), fit.result.coefficients.end(),
                                  [&](const auto& estimate) { return estimate.name == name; });
      ASSERT_NE(c, fit.result.coefficients.end()) << name;
      expected += formatted(c->value, "%.6g") + " ± " + formatted(c->standard_error, "%.2g") + " | ";
    }
    expected += formatted(fit.result.fit_percent, "%.3f") + " | " + formatted(fit.validation_fit_percent, "%.3f") + " |";
    EXPECT_EQ(*row, expected);
  }
  for (const ExperimentRecord& rec : r.identification.records)
    EXPECT_THAT(section, HasSubstr("- `" + std::string(to_string(rec.experiment)) + "`: " + rec.input + ", " +
                                   std::to_string(rec.data.size()) + " samples\n"));
}

//! Linear-interpolation percentile of the finite values, NaN when there is none.
double percentile_of(std::vector<double> values, double q) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(position);
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (position - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

TEST(ReportMarkdown, MonteCarloTableHasEachControllersDivergedCountMedianAndP95) {
  const StudyResult& r = quick_study();
  const std::string section =
      section_of(report_of(r), "## 5. Monte Carlo: " + std::to_string(r.monte_carlo_cases.size()) + " drawn truths", "## ");
  ASSERT_FALSE(section.empty());
  std::vector<std::string> expected =
      head_lines({"controller", "diverged", "max |e| median (rad)", "max |e| p95 (rad)", "chattering median (V/s)",
                  "chattering p95 (V/s)", "peak |u| median (V)", "peak |u| p95 (V)"});
  for (const ControllerStudy& c : r.controllers) {
    EXPECT_EQ(c.monte_carlo.size(), r.monte_carlo_cases.size()) << c.name;
    std::size_t diverged = 0;
    std::vector<double> error, chattering, peak;
    for (const std::optional<RunSummary>& s : c.monte_carlo) {
      if (!s) {
        ++diverged;
        continue;
      }
      error.push_back(s->joint_max);
      chattering.push_back(s->chattering);
      peak.push_back(s->peak_u);
    }
    std::string row = "| " + c.name + " | " + std::to_string(diverged) + " of " + std::to_string(c.monte_carlo.size()) + " |";
    for (const std::vector<double>* values : {&error, &chattering, &peak})
      row += " " + formatted(percentile_of(*values, 0.5)) + " | " + formatted(percentile_of(*values, 0.95)) + " |";
    expected.push_back(row);
  }
  EXPECT_THAT(table_lines_of(section), ElementsAreArray(expected));
}

TEST(ReportMarkdown, RanksTheControllersByTheTuningsObjectiveOnThePaperCase) {
  const StudyResult& r = quick_study();
  ASSERT_TRUE(r.yardstick);
  const Yardstick& y = *r.yardstick;
  std::vector<std::pair<double, std::string>> ranking;
  for (const ControllerStudy& c : r.controllers) {
    const std::optional<RunSummary> s = nominal_of(c);
    ranking.emplace_back(s ? s->joint_iae / y.error + y.chatter_weight * s->chattering / y.chattering +
                                 y.saturation_weight * s->saturated_fraction
                           : std::numeric_limits<double>::infinity(),
                         c.name);
  }
  std::stable_sort(ranking.begin(), ranking.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string expected;
  for (const auto& [cost, name] : ranking)
    expected += (expected.empty() ? "" : ", ") + name + " " + (std::isinf(cost) ? std::string("(diverged)") : formatted(cost, "%.3g"));
  EXPECT_THAT(report_of(r), HasSubstr("costs " + formatted(1.0 + y.chatter_weight) + "): " + expected + ".\n"));
}

TEST(ReportMarkdown, GivesEachClaimPassedInItsJudgementMeasureRatiosAndFinding) {
  const StudyResult& r = quick_study();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<ClaimCheck> claims = {
      {.claim = "first claim", .measure = "measure one", .fuzzy_ratio = 0.25, .threshold = 0.5, .supported = true,
       .ratios = {{"fuzzy", 0.25}, {"classic", 1.0 / 3.0}}, .finding = "Finding one."},
      {.claim = "second claim", .measure = "measure two", .fuzzy_ratio = 3.5, .threshold = 1.5, .supported = false,
       .ratios = {{"fuzzy", 3.5}}, .finding = "Finding two."},
      {.claim = "third claim", .measure = "measure three", .fuzzy_ratio = nan, .threshold = 1.5, .supported = false,
       .ratios = {{"fuzzy", nan}, {"pid", 12345.678}}, .finding = "Finding three."}};
  const std::string md = detail::report_markdown(r, claims, {});
  const std::string section = section_of(md, "## 7. Verdict", "## ");
  ASSERT_FALSE(section.empty());
  EXPECT_THAT(section, HasSubstr("### \"first claim\": supported\n\nmeasure one.\n\n| controller | ratio |\n|---|---|\n"
                                 "| fuzzy | 0.25 |\n| classic | " + formatted(1.0 / 3.0) + " |\n\nFinding one.\n\n"));
  EXPECT_THAT(section, HasSubstr("### \"second claim\": not supported\n\nmeasure two.\n\n| controller | ratio |\n|---|---|\n"
                                 "| fuzzy | 3.5 |\n\nFinding two.\n\n"));
  EXPECT_THAT(section, HasSubstr("### \"third claim\": cannot be judged\n\nmeasure three.\n\n| controller | ratio |\n|---|---|\n"
                                 "| fuzzy | n/a |\n| pid | 1.235e+04 |\n\nFinding three.\n\n"));
  // The study's own claims, each with its judgement.
  const std::string own = section_of(report_of(r), "## 7. Verdict", "## ");
  for (const ClaimCheck& claim : check_claims(r)) {
    const char* judged = std::isnan(claim.fuzzy_ratio) ? "cannot be judged" : claim.supported ? "supported" : "not supported";
    EXPECT_THAT(own, HasSubstr("### \"" + claim.claim + "\": " + judged + "\n\n" + claim.measure + ".\n\n")) << claim.claim;
    for (const auto& [name, ratio] : claim.ratios) EXPECT_THAT(own, HasSubstr("| " + name + " | " + formatted(ratio) + " |\n"));
    EXPECT_THAT(own, HasSubstr("\n" + claim.finding + "\n\n")) << claim.claim;
  }
}

TEST(ReportMarkdown, ListsEachFigureWithItsCaptionAndFile) {
  const StudyResult& r = quick_study();
  const std::vector<detail::FigureEntry> figures = {{"figures/one.png", "Fig. 1: the first"},
                                                    {"figures/sub/two.png", "The second, with a comma"}};
  const std::string md = report_of(r, figures);
  EXPECT_TRUE(md.ends_with("## 9. Figures\n\n"
                           "**Fig. 1: the first**\n\n![Fig. 1: the first](figures/one.png)\n\n"
                           "**The second, with a comma**\n\n![The second, with a comma](figures/sub/two.png)\n\n"))
      << md.substr(md.rfind("## 9."));
  EXPECT_THAT(md, Not(HasSubstr("None drawn")));
}

TEST(ReportMarkdown, SaysNoFigureWasDrawnWhenGivenNone) {
  const std::string md = report_of(quick_study());
  EXPECT_TRUE(md.ends_with("## 9. Figures\n\nNone drawn (`benchmark --no-figures`, or no run to draw).\n\n"));
  EXPECT_THAT(md, Not(HasSubstr("![")));
}

TEST(ReportMarkdown, PrintsADivergedRunAcrossItsRowAndNamesWhy) {
  StudyResult r = quick_study();
  const std::size_t doubled = index_of(JudgingCase::disturbance_x2), friction = index_of(JudgingCase::friction_x3);
  ControllerStudy& first = r.controllers.at(1);
  ControllerStudy& second = r.controllers.at(2);
  first.runs.at(doubled).failure = RunFailure{.time_s = 1.25, .leg = 2, .message = "the state left every bound"};
  second.runs.at(friction).failure = RunFailure{.time_s = 0.0375, .leg = 0, .message = "forward kinematics failed"};
  const std::string md = report_of(r);
  const std::string doubled_section =
      section_of(md, "### " + r.cases[doubled].name + ": every metric, and its change from nominal", "#");
  std::string dashes;
  for (int i = 0; i < 12; ++i) dashes += " - |";
  EXPECT_THAT(table_lines_of(doubled_section),
              ::testing::Contains("| " + first.name + " | diverged at t = 1.25 s (leg 2) |" + dashes));
  const std::string friction_section =
      section_of(md, "### " + r.cases[friction].name + ": every metric, and its change from nominal", "#");
  EXPECT_THAT(table_lines_of(friction_section),
              ::testing::Contains(metric_row(second.name, second.runs[friction], nominal_of(second))));
  EXPECT_THAT(friction_section, HasSubstr("| " + second.name + " | diverged at t = 0.0375 s (legs apart) | - |"));
  EXPECT_THAT(md, HasSubstr("- " + first.name + " on `" + r.cases[doubled].name + "`: the state left every bound\n"));
  EXPECT_THAT(md, HasSubstr("- " + second.name + " on `" + r.cases[friction].name + "`: forward kinematics failed\n"));
  // The relative table says "diverged" in that cell.
  const std::vector<std::string> relative = table_lines_of(section_of(md, "### max |e| relative to the nominal case", "#"));
  ASSERT_EQ(relative.size(), 2 + r.cases.size());
  const std::string row = relative[2 + doubled];
  std::vector<std::string> cells;
  for (std::size_t at = 1, next; (next = row.find(" |", at)) != std::string::npos; at = next + 2) cells.push_back(row.substr(at + 1, next - at - 1));
  ASSERT_EQ(cells.size(), 1 + r.controllers.size()) << row;
  EXPECT_EQ(cells[0], r.cases[doubled].name);
  EXPECT_EQ(cells[2], "diverged") << row;
}

TEST(ReportMarkdown, WithoutAYardstickSaysTheGainsWereReadAndRanksNothing) {
  StudyResult r = quick_study();
  r.yardstick.reset();
  for (ControllerStudy& c : r.controllers) {
    c.tuning.reset();
    c.gains_source = "file gains/" + c.name + ".yaml";
  }
  const std::string md = report_of(r);
  const std::string gains = section_of(md, "## 2. The gains", "## ");
  EXPECT_THAT(gains, HasSubstr("The gains were read, not tuned (`--gains-dir`); the source of each is below.\n"));
  std::vector<std::string> expected =
      head_lines({"controller", "source", "evaluations", "cost at start", "cost tuned", "parameters"});
  for (const ControllerStudy& c : r.controllers) expected.push_back("| " + c.name + " | " + c.gains_source + " |  | | |  |");
  EXPECT_THAT(table_lines_of(gains), ElementsAreArray(expected));
  EXPECT_THAT(md, Not(HasSubstr("Overall, by the tuning's own objective")));
}

}  // namespace
}  // namespace fsmc::study
