#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <fstream>
#include <sstream>

#include "cli_runner.hpp"
#include "fsmc/tuning/objective.hpp"
#include "fsmc/tuning/search.hpp"

namespace fsmc {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::StartsWith;
namespace fs = std::filesystem;

using test::short_scenario;
using test::line_count;

TEST(TuneCommand, HelpListsItsOptions) {
  const auto r = test::run_fuzzysmc("tune --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* option : {"--scenario", "--controller", "--plant", "--weights", "--max-error", "--robust",
                             "--max-evals", "--max-time", "--seed", "--param", "--fix", "--pareto", "--out", "--quiet"})
    EXPECT_THAT(r.out, HasSubstr(option));
}

TEST(TuneCommand, WritesGainsThatSimulateReadsBackToTheReportedCost) {
  const test::ScratchFolder folder("tune");
  const std::string scenario = short_scenario(folder);
  const fs::path out = folder / "tuned";
  const auto r = test::run_fuzzysmc("tune --scenario " + scenario + " --controller boundary --max-evals 60 --seed 3 --out " +
                                    out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("boundary controller on 1 case (nominal)"));
  EXPECT_THAT(r.err, HasSubstr("tune: done 60/60 evaluations")) << "the last progress line, plain off a terminal";

  const auto result = nlohmann::json::parse(test::slurp(out / "result.json"));
  EXPECT_EQ(result["controller"], "boundary");
  EXPECT_EQ(result["evaluations"], 60);
  EXPECT_EQ(result["termination"], "budget_reached");  // issue 21: "evaluation_budget" before
  EXPECT_EQ(result["budget"], "evaluations");
  EXPECT_EQ(result["search"]["seed"], 3);
  // The options as their field tables describe them: a key for every field, the flags' values.
  for (const auto& f : tuning::search_option_fields) EXPECT_TRUE(result["search"].contains(std::string(f.name))) << f.name;
  for (const auto& f : tuning::objective_option_fields)
    EXPECT_TRUE(result["objective"].contains(std::string(f.name))) << f.name;
  EXPECT_EQ(result["search"].size(), tuning::search_option_fields.size());
  EXPECT_EQ(result["search"]["max_evaluations"], 60);
  EXPECT_EQ(result["search"]["max_time_s"], nullptr) << "no time budget";
  EXPECT_EQ(result["search"]["global_algorithm"], "crs2_lm") << "the struct's own default";
  EXPECT_EQ(result["objective"]["max_error"], nullptr);
  EXPECT_GT(result["references"]["chatter_v_s"].get<double>(), 0.0) << "measured on the start";
  EXPECT_LE(result["best"]["cost"].get<double>(), result["start"]["cost"].get<double>());
  ASSERT_EQ(result["parameters"].size(), 5u);
  EXPECT_EQ(result["parameters"][4]["name"], "phi");
  EXPECT_EQ(line_count(test::slurp(out / "history.csv")), 61u);
  const std::string gains = test::slurp(out / "gains.yaml");
  EXPECT_THAT(gains, HasSubstr("controllers:\n  boundary:\n    surface: {c0: "));

  // `simulate --gains` reproduces the tuned run: the same mean iae over the legs.
  const fs::path sim = folder / "sim";
  const auto s = test::run_fuzzysmc("simulate --scenario " + scenario + " --controller boundary --gains " +
                                    (out / "gains.yaml").string() + " --quiet --out " + sim.string());
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto metrics = nlohmann::json::parse(test::slurp(sim / "metrics.json"));
  double iae = 0.0;
  for (const auto& leg : metrics["legs"]) iae += leg["iae"].get<double>();
  EXPECT_DOUBLE_EQ(iae / 3.0, result["best"]["cases"][0]["error"].get<double>());
}

TEST(TuneCommand, TunesOnTheRobustSetAndAgainstAHardGoal) {
  const test::ScratchFolder folder("tune-robust");
  const std::string scenario = short_scenario(folder);
  auto r = test::run_fuzzysmc("tune --scenario " + scenario + " --controller pid --robust --aggregate worst --max-evals 15 --quiet --out " +
                              (folder / "robust").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty() && r.err.empty()) << "--quiet";
  auto result = nlohmann::json::parse(test::slurp(folder / "robust" / "result.json"));
  EXPECT_EQ(result["cases"].size(), 5u);
  EXPECT_EQ(result["objective"]["aggregation"], "worst");

  r = test::run_fuzzysmc("tune --scenario " + scenario + " --controller boundary --max-error 1e-4 --max-evals 120 --quiet --out " +
                         (folder / "goal").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  result = nlohmann::json::parse(test::slurp(folder / "goal" / "result.json"));
  EXPECT_EQ(result["objective"]["max_error"], 1e-4);
  EXPECT_EQ(result["objective"]["error_weight"], 0.0) << "a hard goal alone minimises chattering";
  EXPECT_EQ(result["search"]["global_algorithm"], "isres");
  EXPECT_EQ(result["search"]["local_algorithm"], "cobyla");
  EXPECT_TRUE(result["best"]["feasible"].get<bool>());
  EXPECT_LE(result["best"]["max_abs_error"].get<double>(), 1e-4 * (1 + 1e-6));
}

TEST(TuneCommand, StartsFromAGainsFileOnAnotherPlant) {
  const test::ScratchFolder folder("tune-start");
  const std::string scenario = short_scenario(folder);
  std::ofstream(folder / "start.yaml") << "controllers:\n  pid: {kp: 2000, ki: 20000, kd: 1}\n";
  std::ofstream(folder / "plant.yaml") << "plant: {a0: 0, a1: 130000, a2: 480, b0: 3100}\n";
  const auto r = test::run_fuzzysmc("tune --scenario " + scenario + " --controller pid --gains " +
                                    (folder / "start.yaml").string() + " --plant " + (folder / "plant.yaml").string() +
                                    " --fix kd=1 --max-evals 10 --quiet --out " + (folder / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto result = nlohmann::json::parse(test::slurp(folder / "out" / "result.json"));
  EXPECT_EQ(result["parameters"][0]["given"], 2000.0);
  EXPECT_EQ(result["parameters"][1]["given"], 20000.0);
  EXPECT_EQ(result["parameters"][2]["fixed"], true);
  EXPECT_EQ(result["parameters"][2]["best"], 1.0);
  EXPECT_EQ(result["start"]["cost"], 1.1);
}

TEST(TuneCommand, SweepsTheParetoFront) {
  const test::ScratchFolder folder("tune-pareto");
  const std::string scenario = short_scenario(folder);
  const fs::path out = folder / "pareto";
  const auto r = test::run_fuzzysmc("tune --pareto --pareto-points 3 --scenario " + scenario +
                                    " --controller classic --max-evals 20 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("Pareto front of the classic controller: 3 points"));
  EXPECT_EQ(line_count(test::slurp(out / "pareto.csv")), 4u);
  EXPECT_GE(line_count(test::slurp(out / "front.csv")), 2u);
  for (const char* file : {"result.json", "gains-1.yaml", "gains-2.yaml", "gains-3.yaml"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  const auto result = nlohmann::json::parse(test::slurp(out / "result.json"));
  EXPECT_EQ(result["points"].size(), 3u);
  if (fs::exists("/usr/bin/gnuplot")) {
    const std::string png = test::slurp(out / "pareto.png");
    EXPECT_THAT(png, StartsWith("\x89PNG"));
  }
}

TEST(TuneCommand, StopsOnSigintAndStillWritesTheBestSoFar) {
  const test::ScratchFolder folder("tune-sigint");
  const fs::path out = folder / "out";
  // A budget that would take minutes; the signal comes once the search has reported progress.
  const std::string script = "cd '" FSMC_SOURCE_DIR "' && ('" FSMC_EXECUTABLE "' tune --controller fuzzy --max-evals 100000 --out '" +
                             out.string() + "' >'" + (folder / "stdout").string() + "' 2>'" + (folder / "stderr").string() +
                             "' & pid=$!; for i in $(seq 600); do grep -q 'tune:' '" + (folder / "stderr").string() +
                             "' && break; sleep 0.1; done; kill -INT $pid; wait $pid; echo $? >'" +
                             (folder / "status").string() + "')";
  ASSERT_EQ(std::system(script.c_str()), 0);
  EXPECT_EQ(test::slurp(folder / "status"), "130\n") << test::slurp(folder / "stderr");
  const auto result = nlohmann::json::parse(test::slurp(out / "result.json"));
  EXPECT_EQ(result["termination"], "user_stop");
  EXPECT_LT(result["evaluations"].get<int>(), 100000);
  EXPECT_TRUE(fs::exists(out / "gains.yaml"));
  EXPECT_TRUE(fs::exists(out / "history.csv"));
}

struct BadInput {
  const char* name;
  const char* arguments;
  const char* message;  //!< a regular expression the one line must contain
};

void PrintTo(const BadInput& bad, std::ostream* os) { *os << bad.name; }

class TuneCommandBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(TuneCommandBadInput, FailsWithOneLineExitTwoAndNoOutput) {
  const BadInput& bad = GetParam();
  const test::ScratchFolder scratch(bad.name);
  const fs::path out = scratch / "out";
  const auto r = test::run_fuzzysmc(std::string("tune ") + bad.arguments + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(line_count(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, StartsWith("fuzzysmc: "));
  EXPECT_THAT(r.err, ContainsRegex(bad.message));
  EXPECT_FALSE(fs::exists(out)) << "output written for a failed run";
}

INSTANTIATE_TEST_SUITE_P(
    Arguments, TuneCommandBadInput,
    ::testing::Values(
        BadInput{"lower_above_upper", "--param c0=5e4:1e3",
                 R"(parameter c0: the lower bound 50000 is above the upper bound 1000)"},
        BadInput{"negative_weight", "--weights error=1,chatter=-0.1", R"(--weights .*the chatter weight must be finite and >= 0)"},
        BadInput{"unknown_weight", "--weights error=1,chatty=1", R"(unknown weight 'chatty')"},
        // Issue 20: an empty --weights was accepted, and weights near 1e308 overflowed the cost,
        // which called the paper's stable gains divergent and wrote the start as the result.
        BadInput{"empty_weights", "--weights ''", R"(--weights '': expected NAME=NUMBER items .*got nothing)"},
        BadInput{"overflowing_weights", "--weights error=1e308,chatter=1e308",
                 R"(--weights: the weights error=1e\+308, chatter=1e\+308, saturation=10 sum to more than 100)"},
        BadInput{"heavy_pareto_sweep", "--pareto --pareto-weights 0.001:1000",
                 R"(--pareto-weights: at its largest chatter weight, the weights .* sum to more than 100)"},
        BadInput{"unknown_parameter", "--controller classic --param phi=1:2",
                 R"('phi' is not a parameter of the classic controller \(expected one of c0, c1, k, epsilon\))"},
        BadInput{"unknown_fixed", "--fix alpha=1", R"('alpha' is not a parameter of the fuzzy controller)"},
        BadInput{"zero_budget", "--max-evals 0", R"(--max-evals: expected a whole number from 1 to 2147483647, got '0')"},
        BadInput{"zero_time", "--max-time 0", R"(--max-time: expected a number that is > 0 \(or infinite for no limit\), got '0')"},
        BadInput{"bad_goal", "--max-error -1", R"(--max-error: expected a number that is finite and > 0)"},
        BadInput{"bad_measure", "--measure mse", R"(--measure: expected iae, ise, itae, rms or max_abs_error)"},
        BadInput{"bad_controller", "--controller smc", R"(--controller: expected classic, boundary, fuzzy, super_twisting(, [a-z_]+)* or [a-z_]+, got 'smc')"},
        BadInput{"bad_algorithm", "--global lbfgs", R"(--global: expected none, crs2_lm, .* or cobyla \(or NLopt's name, e.g. GN_CRS2_LM\), got 'lbfgs')"},
        BadInput{"local_as_global", "--global bobyqa", R"(--global must be a global algorithm)"},
        BadInput{"bad_bounds_text", "--param c0=1", R"(--param c0=1: expected NAME=LOWER:UPPER)"},
        BadInput{"bad_pareto", "--pareto --pareto-weights 1:0.1", R"(--pareto-weights: HIGHEST must be > LOWEST, got '1:0.1')"},
        BadInput{"missing_scenario", "--scenario nonexistent.yaml", R"(nonexistent\.yaml)"},
        // Issue 20: a plant whose fit left a coefficient undetermined was tuned on.
        BadInput{"undetermined_plant", "--plant " FSMC_SOURCE_DIR "/tests/corpus/plant/undetermined_coefficient.yaml",
                 R"(undetermined_coefficient\.yaml:[0-9]+: standard_errors\.a1: the fit did not determine this coefficient)"}),
    [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace fsmc
