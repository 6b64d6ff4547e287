// write_study() with figures=false into an io::OutputFolder in a scratch folder, checked against
// what is on disk after it returns: exactly the files it returns (report.md, results.json and one
// traces/<controller>.csv per controller whose nominal run completed) and the marker listing
// them, nothing beside the target; results.json holding the result's numbers (the StudyResult is
// the source) and being the document results_json() builds for the study's own claims; report.md
// being report_markdown()'s with no figure; and each trace CSV parsing back to the trace's
// samples, one row per sample and leg, every number equal to the trace's.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fsmc/io/output_folder.hpp"
#include "fsmc/study/study.hpp"
#include "fsmc/study/verdict.hpp"
#include "quick_study.hpp"
#include "report_parts.hpp"
#include "support/scratch_folder.hpp"

namespace fsmc::study {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::UnorderedElementsAreArray;
using test::quick_study;

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

//! Every regular file below `root`, relative, with '/'.
std::set<std::string> files_below(const fs::path& root) {
  std::set<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file()) files.insert(fs::relative(entry.path(), root).generic_string());
  return files;
}

//! The files the marker lists (its lines after "files:").
std::set<std::string> listed_in_marker(const fs::path& folder) {
  std::set<std::string> listed;
  bool in_list = false;
  for (const std::string& line : test::lines_of(slurp(folder / io::output_marker))) {
    if (in_list) listed.insert(line);
    if (line == "files:") in_list = true;
  }
  return listed;
}

std::vector<std::string> written_study(const StudyResult& r, const fs::path& target) {
  io::OutputFolder out(target, {});
  return write_study(r, out, false);
}

TEST(WriteStudy, WithoutFiguresWritesExactlyTheFilesItReturns) {
  const fsmc::test::ScratchFolder scratch("write-study-files");
  const fs::path target = scratch / "study";
  const StudyResult& r = quick_study();
  const std::vector<std::string> files = written_study(r, target);

  std::vector<std::string> expected = {"report.md", "results.json"};
  for (const ControllerStudy& c : r.controllers) {
    ASSERT_FALSE(c.runs.front().failure) << c.name << ": the quick study's nominal runs complete";
    expected.push_back("traces/" + c.name + ".csv");
  }
  EXPECT_THAT(files, UnorderedElementsAreArray(expected));
  EXPECT_EQ(std::set<std::string>(files.begin(), files.end()).size(), files.size()) << "no file returned twice";

  std::set<std::string> on_disk = files_below(target);
  EXPECT_EQ(on_disk.erase(std::string(io::output_marker)), 1u) << "the folder is marked as fuzzysmc's";
  EXPECT_EQ(on_disk, std::set<std::string>(expected.begin(), expected.end()));
  EXPECT_FALSE(fs::exists(target / "figures")) << "figures=false draws none";
  EXPECT_EQ(listed_in_marker(target), std::set<std::string>(expected.begin(), expected.end()));
  std::set<std::string> beside;
  for (const auto& entry : fs::directory_iterator(scratch.path())) beside.insert(entry.path().filename().string());
  EXPECT_EQ(beside, std::set<std::string>{"study"}) << "no staging folder or lock left beside the target";
}

TEST(WriteStudy, WritesTheResultsNumbersAndTheWritersDocumentsForTheStudysClaims) {
  const fsmc::test::ScratchFolder scratch("write-study-documents");
  const fs::path target = scratch / "study";
  const StudyResult& r = quick_study();
  (void)written_study(r, target);
  const std::vector<ClaimCheck> claims = check_claims(r);

  const std::string results_text = slurp(target / "results.json");
  ASSERT_TRUE(results_text.ends_with("}\n"));
  const nlohmann::json results = nlohmann::json::parse(results_text);
  EXPECT_EQ(results, nlohmann::json::parse(detail::results_json(r, claims).dump()));
  // The numbers as the struct has them, through the file's text.
  for (const ControllerStudy& c : r.controllers) {
    for (std::size_t k = 0; k < r.cases.size(); ++k) {
      const nlohmann::json& run = results.at("controllers").at(c.name).at("cases").at(r.cases[k].name);
      if (c.runs[k].failure) continue;
      const RunSummary s = test::expected_summary(c.runs[k].metrics);
      for (const test::ExpectedField& field : test::expected_fields())
        EXPECT_DOUBLE_EQ(run.at("summary").at(field.key).get<double>(), s.*field.value)
            << c.name << " " << r.cases[k].name << " " << field.key;
      for (std::size_t leg = 0; leg < 3; ++leg)
        EXPECT_EQ(run.at("legs").at(leg).at("iae").get<double>(), c.runs[k].metrics.legs[leg].error.iae)
            << c.name << " " << r.cases[k].name << " leg " << leg + 1;
    }
  }
  ASSERT_EQ(results.at("verdict").size(), claims.size());
  for (std::size_t i = 0; i < claims.size(); ++i) {
    EXPECT_EQ(results["verdict"][i].at("claim").get<std::string>(), claims[i].claim);
    EXPECT_EQ(results["verdict"][i].at("supported").get<bool>(), claims[i].supported) << claims[i].claim;
  }

  const std::string report = slurp(target / "report.md");
  EXPECT_EQ(report, detail::report_markdown(r, claims, {}));
  EXPECT_TRUE(report.ends_with("## 9. Figures\n\nNone drawn (`benchmark --no-figures`, or no run to draw).\n\n"));
  for (const ControllerStudy& c : r.controllers) EXPECT_THAT(report, HasSubstr("\n| " + c.name + " | ")) << c.name;
}

//! The fields of a CSV line.
std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

double number(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  EXPECT_TRUE(!text.empty() && *end == '\0') << "'" << text << "' is not a number";
  return value;
}

TEST(WriteStudy, TracesParseBackWithARowPerSampleAndLegHoldingTheTracesNumbers) {
  const fsmc::test::ScratchFolder scratch("write-study-traces");
  const fs::path target = scratch / "study";
  const StudyResult& r = quick_study();
  (void)written_study(r, target);
  for (const ControllerStudy& c : r.controllers) {
    const Trace& trace = c.runs.front().trace;
    ASSERT_GT(trace.size(), 0u) << c.name;
    const std::vector<std::string> lines = test::lines_of(slurp(target / "traces" / (c.name + ".csv")));
    ASSERT_EQ(lines.size(), 1 + 3 * trace.size()) << c.name << ": a header, then a row per sample and leg";
    EXPECT_EQ(lines.front(), "t_s,leg,theta_d_rad,theta_rad,e_rad,s,u_v,x_d_mm,y_d_mm,x_mm,y_mm") << c.name;
    std::size_t mismatches = 0;
    for (std::size_t k = 0; k < trace.size(); ++k)
      for (std::size_t leg = 0; leg < 3; ++leg) {
        const std::vector<std::string> f = fields_of(lines[1 + 3 * k + leg]);
        ASSERT_EQ(f.size(), 11u) << c.name << " row " << 1 + 3 * k + leg;
        const LegTrace& l = trace.legs[leg];
        const std::vector<double> expected = {trace.time_s()[k],
                                              static_cast<double>(leg + 1),
                                              l.reference[k],
                                              l.position[k],
                                              l.error[k],
                                              l.surface[k],
                                              l.u[k],
                                              1e3 * trace.task_desired_m()[k].x(),
                                              1e3 * trace.task_desired_m()[k].y(),
                                              1e3 * trace.task_actual_m[k].x(),
                                              1e3 * trace.task_actual_m[k].y()};
        for (std::size_t i = 0; i < expected.size(); ++i)
          if (number(f[i]) != expected[i] && ++mismatches <= 5)
            ADD_FAILURE() << c.name << " sample " << k << " leg " << leg + 1 << " column " << i << ": '" << f[i]
                          << "' is not " << expected[i];
      }
    EXPECT_EQ(mismatches, 0u) << c.name;
  }
}

TEST(WriteStudy, LeavesOutTheTraceOfAControllerWhoseNominalRunDiverged) {
  StudyResult r = quick_study();
  ControllerStudy& diverged = r.controllers.back();
  diverged.runs.front().failure = RunFailure{.time_s = 2.5, .leg = 3, .message = "the state left every bound"};
  diverged.runs.front().trace = Trace{};
  const fsmc::test::ScratchFolder scratch("write-study-diverged");
  const fs::path target = scratch / "study";
  const std::vector<std::string> files = written_study(r, target);

  std::vector<std::string> expected = {"report.md", "results.json"};
  for (const ControllerStudy& c : r.controllers)
    if (&c != &diverged) expected.push_back("traces/" + c.name + ".csv");
  EXPECT_THAT(files, UnorderedElementsAreArray(expected));
  std::set<std::string> on_disk = files_below(target);
  on_disk.erase(std::string(io::output_marker));
  EXPECT_EQ(on_disk, std::set<std::string>(expected.begin(), expected.end()));
  const nlohmann::json results = nlohmann::json::parse(slurp(target / "results.json"));
  EXPECT_EQ(results.at("controllers").at(diverged.name).at("cases").at(r.cases.front().name).at("diverged").at("leg"), 3);
  EXPECT_THAT(slurp(target / "report.md"), HasSubstr("| " + diverged.name + " | diverged at t = 2.5 s (leg 3) | - |"));
}

}  // namespace
}  // namespace fsmc::study
