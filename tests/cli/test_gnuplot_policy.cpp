// The one gnuplot policy (io::require_gnuplot): a command that will draw figures checks for gnuplot
// before it computes anything; without it, one line naming gnuplot and how to go without figures,
// a non-zero exit and nothing written. `tune --pareto` and `benchmark` draw figures by default and
// take --no-figures; `identify` draws one only when asked (--plot).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace fsmc {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;
namespace fs = std::filesystem;

//! The names below `folder`, relative to it.
std::vector<std::string> names_in(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& [name, content] : test::tree_of(folder)) names.push_back(name);
  return names;
}

//! A PATH without gnuplot: one empty folder (fuzzysmc itself is run by its full name).
std::string without_gnuplot(const test::ScratchFolder& scratch) {
  fs::create_directories(scratch / "bin");
  return "PATH='" + (scratch / "bin").string() + "'";
}

void expect_one_line_naming_gnuplot(const test::CommandResult& r, const std::string& how_to_go_without) {
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, StartsWith("fuzzysmc: gnuplot is not on the PATH"));
  EXPECT_THAT(r.err, HasSubstr(how_to_go_without));
  EXPECT_THAT(r.err, HasSubstr("nothing was written"));
}

TEST(GnuplotPolicy, IdentifyWithPlotFailsBeforeTheFitAndWritesNeitherFile) {
  const test::ScratchFolder scratch("gnuplot-identify");
  const auto r = test::run_fuzzysmc_in(scratch, without_gnuplot(scratch),
                                       "identify --data " FSMC_SOURCE_DIR "/scenarios/servo-step.csv --out plant.yaml "
                                       "--plot fit.png");
  expect_one_line_naming_gnuplot(r, "leave out --plot");
  EXPECT_EQ(r.out, "") << "the fit's report: the fit ran";
  EXPECT_EQ(names_in(scratch), std::vector<std::string>{"bin"});
}

TEST(GnuplotPolicy, IdentifyWithoutPlotNeedsNoGnuplot) {
  const test::ScratchFolder scratch("gnuplot-identify-no-plot");
  const auto r = test::run_fuzzysmc_in(scratch, without_gnuplot(scratch),
                                       "identify --data " FSMC_SOURCE_DIR "/scenarios/servo-step.csv --out plant.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(scratch / "plant.yaml"));
}

TEST(GnuplotPolicy, TuneParetoFailsBeforeTheSweepAndWritesNothing) {
  const test::ScratchFolder scratch("gnuplot-tune");
  const std::string scenario = test::short_scenario(scratch);
  const auto r = test::run_fuzzysmc_in(scratch, without_gnuplot(scratch),
                                       "tune --pareto --pareto-points 2 --controller classic --max-evals 10 --scenario " +
                                           scenario + " --out out");
  expect_one_line_naming_gnuplot(r, "add --no-figures");
  EXPECT_EQ(names_in(scratch), (std::vector<std::string>{"bin", "short.yaml"}));
}

TEST(GnuplotPolicy, TuneParetoWithNoFiguresWritesEverythingButThePng) {
  const test::ScratchFolder scratch("gnuplot-tune-no-figures");
  const std::string scenario = test::short_scenario(scratch);
  const auto r = test::run_fuzzysmc_in(scratch, without_gnuplot(scratch),
                                       "tune --pareto --no-figures --pareto-points 2 --controller classic --max-evals 10 "
                                       "--scenario " + scenario + " --out out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* file : {"pareto.csv", "front.csv", "result.json", "gains-1.yaml", "gains-2.yaml"})
    EXPECT_TRUE(fs::exists(scratch / "out" / file)) << file;
  EXPECT_FALSE(fs::exists(scratch / "out" / "pareto.png"));
  EXPECT_THAT(r.out, Not(HasSubstr("pareto.png")));
}

TEST(GnuplotPolicy, BenchmarkFailsBeforeTheStudyAndWritesNothing) {
  const test::ScratchFolder scratch("gnuplot-benchmark");
  // Not --quiet: the study's first progress line would make a second line on stderr.
  const auto r = test::run_fuzzysmc_in(scratch, without_gnuplot(scratch),
                                       "benchmark --quick --scenario " FSMC_SOURCE_DIR "/scenarios/paper.yaml --out study");
  expect_one_line_naming_gnuplot(r, "add --no-figures");
  EXPECT_EQ(names_in(scratch), std::vector<std::string>{"bin"});
}

TEST(GnuplotPolicy, BenchmarkWithNoFiguresWritesTheReportAndNoPng) {
  const test::ScratchFolder scratch("gnuplot-benchmark-no-figures");
  const auto r = test::run_fuzzysmc_in(scratch, without_gnuplot(scratch),
                                       "benchmark --quick --quiet --no-figures --scenario " FSMC_SOURCE_DIR
                                       "/scenarios/paper.yaml --out study");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(scratch / "study" / "results.json"));
  EXPECT_TRUE(fs::exists(scratch / "study" / "traces" / "classic.csv"));
  EXPECT_FALSE(fs::exists(scratch / "study" / "figures"));
  for (const std::string& name : names_in(scratch / "study")) EXPECT_NE(fs::path(name).extension(), ".png") << name;
  const std::string report = test::slurp(scratch / "study" / "report.md");
  EXPECT_THAT(report, HasSubstr("## 9. Figures\n\nNone drawn"));
  EXPECT_THAT(report, Not(HasSubstr(".png")));
}

}  // namespace
}  // namespace fsmc
