// `simulate --flc` and `tune --flc`: a rule base from a file as the fuzzy switching law. The
// exported diagonal controller, read back, must run the closed loop of the built-in one (the
// reference is FuzzySmc's closed form, not our reader); what cannot be run is refused naming
// the file and line, and nothing is written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace fsmc {
namespace {

namespace fs = std::filesystem;
using test::run_fuzzysmc;
using test::slurp;

const std::string gains = " --gains tests/cli/golden/gains.yaml";

nlohmann::json metrics_of(const fs::path& folder) { return nlohmann::json::parse(slurp(folder / "metrics.json")); }

TEST(FlcOption, TheExportedRuleBaseRunsTheDiagonalControllersLoop) {
  const test::ScratchFolder scratch("flc-loop");
  const auto r = run_fuzzysmc("simulate --controller fuzzy --quiet" + gains + " --out " + (scratch / "built-in").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json reference = metrics_of(scratch / "built-in");
  for (const char* file : {"tests/cli/golden/fuzzy.fll", "tests/cli/golden/fuzzy.fis"}) {
    const auto out = scratch / fs::path(file).extension().string().substr(1);
    const auto f = run_fuzzysmc("simulate --controller fuzzy --quiet" + gains + " --flc " + file + " --out " + out.string());
    ASSERT_EQ(f.exit_code, 0) << f.err;
    const nlohmann::json m = metrics_of(out);
    EXPECT_EQ(m["flc"], file);
    // The laws agree to ~1e-15 V a step (tests/io/test_fuzzy_interchange.cpp); 11 500 steps of
    // the closed loop leave them equal to far better than 1e-9.
    for (std::size_t leg = 0; leg < 3; ++leg)
      for (const char* key : {"iae", "rms", "max_abs_error", "chattering", "energy", "peak_u"}) {
        const double want = reference["legs"][leg][key];
        EXPECT_NEAR(m["legs"][leg][key].get<double>(), want, 1e-9 * std::abs(want)) << file << " leg " << leg << " " << key;
      }
  }
}

TEST(FlcOption, WhatCannotRunIsRefusedWithTheFileAndLineAndNothingIsWritten) {
  const test::ScratchFolder scratch("flc-refused");
  std::string text = slurp(FSMC_SOURCE_DIR "/tests/cli/golden/fuzzy.fll");
  const auto at = text.find("defuzzifier: Centroid 1000");
  ASSERT_NE(at, std::string::npos);
  const auto sugeno = scratch / "sugeno.fll";
  std::ofstream(sugeno) << std::string(text).replace(at, 26, "defuzzifier: WeightedAverage TakagiSugeno");
  const auto out = scratch / "out";
  for (const char* command : {"simulate", "tune --max-evals 2"}) {
    const auto r = run_fuzzysmc(std::string(command) + " --controller fuzzy --quiet" + gains + " --flc " +
                                sugeno.string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
    EXPECT_THAT(r.err, ::testing::HasSubstr(sugeno.string() + ":25: defuzzifier: WeightedAverage (a Takagi-Sugeno system) is unsupported"));
    EXPECT_FALSE(fs::exists(out)) << command;
  }
  const auto r = run_fuzzysmc("simulate --controller classic --quiet --flc tests/cli/golden/fuzzy.fll --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, ::testing::HasSubstr("--flc: a rule base is the fuzzy controller's switching law"));
  EXPECT_FALSE(fs::exists(out));
}

TEST(FlcOption, TuneLeavesTheDiagonalScalingsAlone) {
  const test::ScratchFolder scratch("flc-tune");
  const auto out = scratch / "tuned";
  const auto r = run_fuzzysmc("tune --controller fuzzy --quiet --max-evals 12 --starts 1 --threads 1" + gains +
                              " --flc tests/cli/golden/fuzzy.fll --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string tuned = slurp(out / "gains.yaml");
  EXPECT_THAT(tuned, ::testing::HasSubstr("--flc tests/cli/golden/fuzzy.fll"));
  EXPECT_THAT(tuned, ::testing::HasSubstr("input_scale: 0.37\n"));
  EXPECT_THAT(tuned, ::testing::HasSubstr("output_scale: 0.52\n"));
  EXPECT_THAT(tuned, ::testing::HasSubstr("spread_alpha: 1.3\n"));
  const nlohmann::json result = nlohmann::json::parse(slurp(out / "result.json"));
  for (const auto& p : result["parameters"]) {
    const std::string name = p["name"];
    EXPECT_EQ(p["fixed"].get<bool>(), name == "input_scale" || name == "output_scale" || name == "spread_alpha") << name;
  }
}

}  // namespace
}  // namespace fsmc
