#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace fsmc {
namespace {

namespace fs = std::filesystem;

TEST(BenchmarkCommand, QuickStudyWritesEveryFileAndEveryFiniteMetric) {
  const fs::path out = test::scratch_folder("benchmark") / "study";
  const auto r = test::run_fuzzysmc("benchmark --quick --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* file : {"report.md", "results.json", "traces/classic.csv", "traces/fuzzy.csv", "traces/boundary.csv",
                           "traces/pid.csv", "figures/fig6_task_velocity.png", "figures/fig7_limb_A1B1C.png",
                           "figures/fig8_limb_A2B2C.png", "figures/fig9_limb_A3B3C.png", "figures/tracking_errors.png",
                           "figures/control_u.png", "figures/sliding_variable.png", "figures/path.png",
                           "figures/fuzzy_map.png", "figures/pareto.png"})
    EXPECT_TRUE(fs::exists(out / file)) << file;

  const auto results = nlohmann::json::parse(test::slurp(out / "results.json"));
  const std::vector<std::string> cases = {"nominal", "model_+20", "model_-20", "model_+40", "model_-40",
                                          "disturbance_x2", "actuator_limit", "period_2ms", "position_only"};
  for (const char* controller : {"classic", "boundary", "fuzzy", "pid"}) {
    ASSERT_TRUE(results["controllers"].contains(controller)) << controller;
    for (const std::string& name : cases) {
      const auto& run = results["controllers"][controller]["cases"][name];
      ASSERT_EQ(run["legs"].size(), 3u) << controller << " " << name;
      for (const auto& leg : run["legs"])
        for (const char* key : {"iae", "ise", "itae", "rms", "max_abs_error", "chattering", "energy", "peak_u"})
          EXPECT_TRUE(leg[key].is_number() && std::isfinite(leg[key].get<double>())) << controller << " " << name << " " << key;
      for (const auto& [key, value] : run["summary"].items())
        EXPECT_TRUE(value.is_number() && std::isfinite(value.get<double>())) << controller << " " << name << " " << key;
    }
  }
  EXPECT_EQ(results["verdict"].size(), 4u);
  fs::remove_all(out.parent_path());
}

TEST(BenchmarkCommand, TheSameSeedGivesTheSameResults) {
  const fs::path folder = test::scratch_folder("benchmark-seed");
  const auto a = test::run_fuzzysmc("benchmark --quick --quiet --tuning-evals 15 --out " + (folder / "a").string());
  const auto b = test::run_fuzzysmc("benchmark --quick --quiet --tuning-evals 15 --out " + (folder / "b").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(test::slurp(folder / "a" / "results.json"), test::slurp(folder / "b" / "results.json"));
  fs::remove_all(folder);
}

}  // namespace
}  // namespace fsmc
