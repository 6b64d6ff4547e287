#include <algorithm>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "cli_runner.hpp"
#include "fsmc/core/scenario.hpp"
#include "fsmc/io/gains_yaml.hpp"
#include "fsmc/io/scenario_yaml.hpp"
#include "fsmc/study/study.hpp"

namespace fsmc {
namespace {

namespace fs = std::filesystem;

//! The study's entries in its order (study::study_controllers(): every registered law, each
//! followed by its variants), with the paper's, the baselines' and fuzzy_paper among them.
std::vector<std::string> study_names() {
  std::vector<std::string> names;
  for (const auto& [kind, name] : study::study_controllers()) names.push_back(name);
  for (const char* known : {"classic", "boundary", "fuzzy", "fuzzy_paper", "super_twisting", "pid"})
    EXPECT_NE(std::find(names.begin(), names.end(), known), names.end()) << known;
  return names;
}

TEST(BenchmarkCommand, QuickStudyWritesEveryFileAndEveryFiniteMetric) {
  const test::ScratchFolder scratch("benchmark");
  const fs::path out = scratch / "study";
  const auto r = test::run_fuzzysmc("benchmark --quick --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> controllers = study_names();
  for (const std::string& controller : controllers)
    EXPECT_TRUE(fs::exists(out / ("traces/" + controller + ".csv"))) << controller;
  for (const char* file : {"report.md", "results.json", "figures/fig6_task_velocity.png", "figures/fig7_limb_A1B1C.png",
                           "figures/fig8_limb_A2B2C.png", "figures/fig9_limb_A3B3C.png", "figures/tracking_errors.png",
                           "figures/control_u.png", "figures/sliding_variable.png", "figures/path.png",
                           "figures/fuzzy_map.png", "figures/pareto.png"})
    EXPECT_TRUE(fs::exists(out / file)) << file;

  const auto results = nlohmann::json::parse(test::slurp(out / "results.json"));
  EXPECT_EQ(results["truth"], "mechanism");
  std::vector<std::string> cases;
  for (const auto& c : results["cases"]) cases.push_back(c["name"]);
  EXPECT_EQ(cases.size(), 14u);
  // The tuner's cases and the judges' are disjoint.
  for (const auto& t : results["tuning_cases"])
    EXPECT_EQ(std::find(cases.begin(), cases.end(), t["name"].get<std::string>()), cases.end()) << t["name"];
  for (const char* fit : {"step", "prbs"}) {
    const auto& f = results["plant"]["fits"][fit];
    ASSERT_TRUE(f["converged"].get<bool>()) << fit;
    for (const char* c : {"a1", "a2", "b0"}) EXPECT_GT(f["standard_errors"][c].get<double>(), 0.0) << fit << " " << c;
    EXPECT_GT(f["validation_fit_percent"].get<double>(), 95.0) << fit;
  }
  EXPECT_EQ(results["monte_carlo"]["truths"], 8);
  for (const std::string& controller : controllers) {
    ASSERT_TRUE(results["controllers"].contains(controller)) << controller;
    for (const std::string& name : cases) {
      const auto& run = results["controllers"][controller]["cases"][name];
      ASSERT_EQ(run["legs"].size(), 3u) << controller << " " << name;
      for (const auto& leg : run["legs"])
        for (const char* key : {"iae", "ise", "itae", "rms", "max_abs_error", "chattering", "energy", "peak_u"})
          EXPECT_TRUE(leg[key].is_number() && std::isfinite(leg[key].get<double>())) << controller << " " << name << " " << key;
      for (const char* key : {"joint_iae_rad_s", "joint_rms_rad", "joint_max_abs_error_rad", "task_iae_mm_s",
                              "task_rms_mm", "task_max_abs_error_mm", "chattering_v_s", "energy_v2_s", "peak_u_v",
                              "saturated_fraction", "leg_mismatch_mm", "internal_torque_rms_n_m", "internal_joule_j"}) {
        const auto& value = run["summary"][key];
        EXPECT_TRUE(value.is_number() && std::isfinite(value.get<double>())) << controller << " " << name << " " << key;
      }
    }
  }
  ASSERT_EQ(results["verdict"].size(), 4u);
  for (const auto& claim : results["verdict"]) {
    EXPECT_TRUE(std::isfinite(claim["fuzzy_ratio"].get<double>())) << claim["claim"];
    EXPECT_EQ(claim["ratios"].size(), controllers.size()) << claim["claim"];
  }
  // The report links every figure it lists, and every figure it links exists.
  const std::string report = test::slurp(out / "report.md");
  // Issue 9, item 6: the scenario's sections the study does not use are named, not ignored silently.
  EXPECT_NE(report.find("`controller_model:` is replaced by the identified fit"), std::string::npos);
  EXPECT_NE(report.find("`plant:` is used by no run: the `mechanism` truth"), std::string::npos);
  for (const auto& entry : fs::directory_iterator(out / "figures"))
    EXPECT_NE(report.find("](figures/" + entry.path().filename().string() + ")"), std::string::npos) << entry.path();
}

// Issue 11, finding 6: `--gains-dir` with classic.yaml holding another controller labelled the
// scenario's classic gains "file".
TEST(BenchmarkCommand, AGainsDirFileMustHoldItsControllerAndIsCheckedAtOnce) {
  const test::ScratchFolder folder("benchmark-gains-for");
  fs::create_directories(folder / "gains");
  std::ofstream(folder / "gains" / "classic.yaml") << "controllers:\n  pid: {kp: 1, ki: 0, kd: 0}\n";
  const auto r = test::run_fuzzysmc("benchmark --quick --quiet --gains-dir " + (folder / "gains").string() + " --out " +
                                    (folder / "study").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, ::testing::HasSubstr("classic.yaml:2: controllers: holds no gains for the classic controller"));
  EXPECT_FALSE(fs::exists(folder / "study"));
  // fuzzy_paper.yaml is the fuzzy law's file too: it must hold fuzzy gains.
  fs::remove(folder / "gains" / "classic.yaml");
  std::ofstream(folder / "gains" / "fuzzy_paper.yaml") << "controllers:\n  pid: {kp: 1, ki: 0, kd: 0}\n";
  const auto paper = test::run_fuzzysmc("benchmark --quick --quiet --gains-dir " + (folder / "gains").string() +
                                        " --out " + (folder / "study").string());
  EXPECT_EQ(paper.exit_code, 2);
  EXPECT_EQ(test::line_count(paper.err), 1u) << paper.err;
  EXPECT_THAT(paper.err, ::testing::HasSubstr("fuzzy_paper.yaml:2: controllers: holds no gains for the fuzzy controller"));
  EXPECT_FALSE(fs::exists(folder / "study"));
}

//! A gains file that holds every law's hand-picked gains: the scenario's own, and a law's defaults
//! where paper.yaml leaves it out.
std::string scenario_gains() {
  return io::gains_to_yaml(io::load_scenario(FSMC_SOURCE_DIR "/scenarios/paper.yaml").gains, all_controller_kinds);
}

TEST(BenchmarkCommand, AFullGainsDirReplacesEveryTuning) {
  const test::ScratchFolder folder("benchmark-gains");
  fs::create_directories(folder / "gains");
  for (const std::string& name : study_names()) std::ofstream(folder / "gains" / (name + ".yaml")) << scenario_gains();
  std::ofstream(folder / "gains" / "boundary.yaml") << "controllers:\n  boundary:\n    surface: {c0: 20000, c1: 250}\n"
                                                       "    k: 0.1\n    epsilon: 0.1\n    disturbance_bound: 2000\n"
                                                       "    phi: 4\n";
  // A scenario whose divergence limit is below what the hand-picked laws reach: their runs
  // diverge, and the study must report that and go on.
  std::string scenario = test::slurp(fs::path(FSMC_SOURCE_DIR) / "scenarios" / "paper.yaml");
  const std::string limit = "divergence_limit_rad: 10";
  scenario.replace(scenario.find(limit), limit.size(), "divergence_limit_rad: 3.0e-5");
  std::ofstream(folder / "tight.yaml") << scenario;
  const auto r = test::run_fuzzysmc("benchmark --quick --quiet --scenario " + (folder / "tight.yaml").string() +
                                    " --gains-dir " + (folder / "gains").string() + " --out " + (folder / "study").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto results = nlohmann::json::parse(test::slurp(folder / "study" / "results.json"));
  EXPECT_THAT(results["controllers"]["boundary"]["gains_source"].get<std::string>(), ::testing::StartsWith("file "));
  EXPECT_THAT(results["controllers"]["fuzzy"]["gains_source"].get<std::string>(), ::testing::EndsWith("fuzzy.yaml"));
  std::string lost_name;
  for (const auto& [name, run] : results["controllers"]["fuzzy"]["cases"].items())
    if (run.contains("diverged") && lost_name.empty()) {
      lost_name = name;
      EXPECT_GT(run["diverged"]["time_s"].get<double>(), 0.0);
      EXPECT_FALSE(run.contains("summary"));
    }
  ASSERT_FALSE(lost_name.empty()) << "no fuzzy run exceeded the divergence limit";
  for (const auto& [name, controller] : results["controllers"].items()) {
    EXPECT_FALSE(controller.contains("tuning")) << name;
    EXPECT_FALSE(controller.contains("pareto")) << name;
  }
  EXPECT_FALSE(results.contains("yardstick"));
  EXPECT_FALSE(fs::exists(folder / "study" / "figures" / "pareto.png"));
  const std::string report = test::slurp(folder / "study" / "report.md");
  EXPECT_THAT(report, ::testing::HasSubstr("The gains were read, not tuned"));
  EXPECT_THAT(report, ::testing::HasSubstr("fuzzy on `" + lost_name + "`: "));

  // A malformed gains file is named with its line, and nothing is written.
  std::ofstream(folder / "gains" / "pid.yaml") << "controllers:\n  pid:\n    kp: fast\n    ki: 1\n    kd: 0\n";
  const auto bad = test::run_fuzzysmc("benchmark --quick --quiet --gains-dir " + (folder / "gains").string() +
                                      " --out " + (folder / "bad").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, ::testing::HasSubstr("pid.yaml:3"));
  EXPECT_EQ(test::line_count(bad.err), 1u) << bad.err;
  EXPECT_FALSE(fs::exists(folder / "bad"));
}

// Issue 20: `--gains-dir` with no <controller>.yaml in it ran the whole study on the scenario's
// hand-picked gains (exit 0); a partial folder left the others hand-picked as if they were tuned.
TEST(BenchmarkCommand, AGainsDirIsReadWhereItHasFilesTheRestTunedAndOneWithoutAnyIsRefused) {
  const test::ScratchFolder folder("benchmark-gains-partial");
  fs::create_directories(folder / "empty");
  for (const std::string& dir : {(folder / "empty").string(), std::string("/dev")}) {
    const auto r = test::run_fuzzysmc("benchmark --quick --quiet --gains-dir " + dir + " --out " + (folder / "out").string());
    EXPECT_EQ(r.exit_code, 2) << dir;
    EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
    EXPECT_THAT(r.err, ::testing::HasSubstr("--gains-dir '" + dir + "': holds none of classic.yaml, boundary.yaml"));
    EXPECT_FALSE(fs::exists(folder / "out"));
  }
  fs::create_directories(folder / "gains");
  std::ofstream(folder / "gains" / "pid.yaml") << scenario_gains();
  const auto r = test::run_fuzzysmc("benchmark --quick --tuning-evals 20 --no-figures --gains-dir " +
                                    (folder / "gains").string() + " --out " + (folder / "study").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string tuned;  // every entry but pid, in the study's order
  for (const std::string& name : study_names())
    if (name != "pid") tuned += (tuned.empty() ? "" : ", ") + name;
  EXPECT_THAT(r.err, ::testing::HasSubstr("benchmark: gains read from " + (folder / "gains").string() +
                                          " for pid; tuning " + tuned + "\n"));
  const auto results = nlohmann::json::parse(test::slurp(folder / "study" / "results.json"));
  for (const std::string& name : study_names()) {
    const auto& controller = results["controllers"][name];
    if (name == "pid") {
      EXPECT_THAT(controller["gains_source"].get<std::string>(), ::testing::EndsWith("pid.yaml"));
      EXPECT_FALSE(controller.contains("tuning"));
    } else {
      EXPECT_EQ(controller["gains_source"], "tuned") << name;
      EXPECT_TRUE(controller.contains("tuning")) << name;
    }
  }
  EXPECT_TRUE(results.contains("yardstick")) << "the tuned ones share the one yardstick";
  EXPECT_THAT(test::slurp(folder / "study" / "report.md"),
              ::testing::HasSubstr("Read from `--gains-dir` and not tuned: `pid` (the table names each file)"));
}

TEST(BenchmarkCommand, BadArgumentsFailWithOneLineExitTwoAndNoOutput) {
  const test::ScratchFolder folder("benchmark-bad");
  for (const auto& [arguments, message] : std::vector<std::pair<std::string, std::string>>{
           {"--tuning-evals -3", "--tuning-evals: expected a whole number from 0 to 2147483647, got '-3'"},
           {"--gains-dir " + (folder / "none").string(), "--gains-dir: Directory does not exist"},
           {"--scenario /etc/hostname", "/etc/hostname: expected a YAML mapping at the top level"}}) {
    const auto r = test::run_fuzzysmc("benchmark --quick --quiet " + arguments + " --out " + (folder / "out").string());
    EXPECT_EQ(r.exit_code, 2) << arguments;
    EXPECT_THAT(r.err, ::testing::HasSubstr(message)) << arguments;
    EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
    EXPECT_FALSE(fs::exists(folder / "out")) << arguments;
  }
}

TEST(BenchmarkCommand, TheSameSeedGivesTheSameResults) {
  const test::ScratchFolder folder("benchmark-seed");
  const auto a = test::run_fuzzysmc("benchmark --quick --quiet --tuning-evals 15 --out " + (folder / "a").string());
  const auto b = test::run_fuzzysmc("benchmark --quick --quiet --tuning-evals 15 --out " + (folder / "b").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(test::slurp(folder / "a" / "results.json"), test::slurp(folder / "b" / "results.json"));
}

}  // namespace
}  // namespace fsmc
