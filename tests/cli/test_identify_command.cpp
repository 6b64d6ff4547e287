// `fuzzysmc identify` as a user runs it: the shipped sample fitted, its plant accepted by
// `simulate --plant`, the motor and design modes, the reproducible sample, and every bad input as
// one line on stderr naming file, line and column, exit 2, nothing written; a fit that does not
// converge exits 3 and writes nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/io/scenario_yaml.hpp"

namespace fsmc {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;
namespace fs = std::filesystem;

constexpr double paper_velocity_gain = 3007.476974818719 / 121076.01054457693;  // b0/a1, rad/s per V

TEST(IdentifyCommand, HelpListsItsModesAndOptions) {
  const auto r = test::run_fuzzysmc("identify --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* option : {"--data", "--motor", "--design", "--make-sample", "--a0", "--delay", "--robust", "--out",
                             "--json", "--plot", "--initial-state"})
    EXPECT_THAT(r.out, HasSubstr(option));
}

TEST(IdentifyCommand, FitsTheSampleWritesAPlantSimulateAcceptsAndAFigure) {
  const test::ScratchFolder folder("identify-fit");
  const fs::path model = folder / "model.yaml", png = folder / "fit.png";
  const auto r = test::run_fuzzysmc("identify --data scenarios/servo-step.csv --out " + model.string() + " --plot " +
                                    png.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  for (const char* text : {"a1   =", "velocity_gain b0/a1", "poles (rad/s)", "fit ", "warning: ", "PRBS"})
    EXPECT_THAT(r.out, HasSubstr(text));
  const ThirdOrderPlant plant = io::load_plant(model.string());
  EXPECT_NEAR(plant.b0 / plant.a1, paper_velocity_gain, 1e-3 * paper_velocity_gain);
  EXPECT_EQ(plant.a0, 0.0);
  EXPECT_THAT(test::slurp(png), StartsWith("\x89PNG"));
  // The plant file stands in for the scenario's plant.
  const auto sim = test::run_fuzzysmc("simulate --scenario scenarios/paper.yaml --controller classic --plant " +
                                      model.string() + " --quiet --out " + (folder / "sim").string());
  EXPECT_EQ(sim.exit_code, 0) << sim.err;
  EXPECT_TRUE(fs::exists(folder / "sim" / "metrics.json"));
}

TEST(IdentifyCommand, JsonCarriesTheFitItsUncertaintyAndTheSolver) {
  const auto r = test::run_fuzzysmc("identify --data scenarios/servo-step.csv --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["solver"]["termination"], "converged");  // issue 21: "convergence" before
  EXPECT_EQ(j["solver"]["budget"], "none");
  EXPECT_GT(j["fit_percent"].get<double>(), 99.0);
  EXPECT_EQ(j["coefficients"]["a0"]["estimated"], false);
  EXPECT_EQ(j["combinations"][0]["name"], "velocity_gain");
  EXPECT_EQ(j["correlation"]["names"].size(), 3u);
  EXPECT_EQ(j["poles_rad_s"].size(), 3u);
  EXPECT_GE(j["warnings"].size(), 1u);
}

TEST(IdentifyCommand, RobustAloneMeansHuber) {
  const auto r = test::run_fuzzysmc("identify --data scenarios/servo-step.csv --robust --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["solver"]["fits"], 2);  // least squares, then the robust stage
  const auto cauchy = test::run_fuzzysmc("identify --data scenarios/servo-step.csv --robust cauchy --json");
  ASSERT_EQ(cauchy.exit_code, 0) << cauchy.err;
}

TEST(IdentifyCommand, TheSampleIsReproducibleFromItsOwnCommand) {
  const test::ScratchFolder folder("identify-sample");
  const fs::path again = folder / "servo-step.csv";
  // The command the shipped record says made it, run again with the output elsewhere.
  const std::string shipped = test::slurp(FSMC_SOURCE_DIR "/scenarios/servo-step.csv");
  const std::string made_by = "fuzzysmc identify --make-sample scenarios/servo-step.csv";
  const auto at = shipped.find(made_by);
  ASSERT_NE(at, std::string::npos);
  const std::string flags = shipped.substr(at + made_by.size(), shipped.find('\n', at) - at - made_by.size());
  const auto r = test::run_fuzzysmc("identify --make-sample " + again.string() + flags);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto data_lines = [](const std::string& text) { return text.substr(text.find("t_s,u_v,y_rad")); };
  EXPECT_EQ(data_lines(test::slurp(again)), data_lines(shipped));
  // Another noise seed gives another record.
  const auto other = test::run_fuzzysmc("identify --make-sample " + again.string() + flags + " --noise-seed 2");
  ASSERT_EQ(other.exit_code, 0) << other.err;
  EXPECT_NE(data_lines(test::slurp(again)), data_lines(shipped));
}

TEST(IdentifyCommand, MotorModeSetsTheFitsBesideTheFormula) {
  const auto r = test::run_fuzzysmc("identify");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("the paper's motor"));
  EXPECT_THAT(r.out, HasSubstr("formula"));
  EXPECT_THAT(r.out, HasSubstr("prbs fit"));
  const auto j = nlohmann::json::parse(test::run_fuzzysmc("identify --motor scenarios/paper.yaml --json").out);
  ASSERT_EQ(j["fits"].size(), 2u);
  for (const auto& fit : j["fits"])
    EXPECT_NEAR(fit["plant"]["a1"].get<double>(), j["formula"]["a1"].get<double>(),
                1e-6 * j["formula"]["a1"].get<double>());
}

TEST(IdentifyCommand, MotorExtrasComeFromTheMotorFile) {
  const test::ScratchFolder folder("identify-motor");
  const std::string motor = test::variant_of_paper(folder, "motor.yaml",
                                                   {{"k_e: 3.41 ", "k_e: 3.41\nmotor_extras: {viscous_friction: 0.8}\n#"}});
  const auto j = nlohmann::json::parse(test::run_fuzzysmc("identify --motor " + motor + " --json").out);
  // Friction adds to the damping: the fitted a2 exceeds the formula's, which leaves it out.
  EXPECT_GT(j["fits"][1]["plant"]["a2"].get<double>(), j["formula"]["a2"].get<double>() * 1.001);
  const std::string bad = test::variant_of_paper(folder, "bad.yaml", {{"k_e: 3.41 ", "k_e: 3.41\nmotor_extras: {viscous: 1}\n#"}});
  const auto r = test::run_fuzzysmc("identify --motor " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, ContainsRegex(R"(bad\.yaml:[0-9]+: motor_extras\.viscous: unknown key)"));
}

TEST(IdentifyCommand, DesignPredictsTheStandardErrorsOfAPlannedExperiment) {
  const auto step = test::run_fuzzysmc("identify --design --json");
  ASSERT_EQ(step.exit_code, 0) << step.err;
  const auto s = nlohmann::json::parse(step.out);
  EXPECT_GT(s["coefficients"]["a1"]["relative_standard_error"].get<double>(), 3.0);  // ~400 % for a step
  EXPECT_EQ(s["warnings"].size(), 1u);
  const auto prbs = nlohmann::json::parse(
      test::run_fuzzysmc("identify --design --json --input prbs --clock-ms 5 --duration-s 1 --noise-percent 1").out);
  EXPECT_LT(prbs["coefficients"]["a1"]["relative_standard_error"].get<double>(), 0.04);  // ~3 %
  const auto text = test::run_fuzzysmc("identify --design --input chirp --chirp-end-hz 150");
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_THAT(text.out, HasSubstr("Cramer-Rao"));
}

TEST(IdentifyCommand, ASolverThatDoesNotConvergeExitsThreeAndWritesNothing) {
  const test::ScratchFolder folder("identify-noconv");
  const fs::path model = folder / "out" / "model.yaml";
  const auto r = test::run_fuzzysmc("identify --data scenarios/servo-step.csv --max-iterations 1 --out " + model.string());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, HasSubstr("did not converge"));
  EXPECT_THAT(r.err, HasSubstr("Maximum number of iterations reached after "));
  // Issue 20: the line gave two iteration counts (ours over every solve, Ceres' of the last).
  EXPECT_THAT(r.err, Not(HasSubstr("Number of iterations")));
  EXPECT_THAT(r.err, ::testing::MatchesRegex(".* after [0-9]+ iterations in [0-9]+ solves\\).*"));
  EXPECT_FALSE(fs::exists(model));
}

//! The sample with every y (the third field of each data row) multiplied by `factor`.
std::string scaled_output(const std::string& text, double factor) {
  std::istringstream lines(text);
  std::string out;
  bool header_seen = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#' || !header_seen) {
      header_seen = header_seen || (!line.empty() && line[0] != '#');
      out += line + "\n";
      continue;
    }
    const auto comma = line.rfind(',');
    out += line.substr(0, comma + 1) + format_number(std::stod(line.substr(comma + 1)) * factor + 0.0) + "\n";  // (+ 0.0: no -0)
  }
  return out;
}

// Issue 11, finding 3: an output scaled by 1e300 printed "fit -nan %", wrote `fit_percent: -nan`
// and exited 0. Since issue 20 the record itself is refused (exit 2): its magnitude is named
// before any fit, which would only overflow.
TEST(IdentifyCommand, ARecordWhoseFitWouldOverflowIsRefusedAndNothingWritten) {
  const test::ScratchFolder folder("identify-overflow");
  const fs::path csv = folder / "big.csv", model = folder / "model.yaml", png = folder / "fit.png";
  std::ofstream(csv) << scaled_output(test::slurp(FSMC_SOURCE_DIR "/scenarios/servo-step.csv"), 1e300);
  const auto r = test::run_fuzzysmc("identify --data " + csv.string() + " --out " + model.string() + " --plot " + png.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, HasSubstr(csv.string() + ":1005: column 'y' (field 3): the largest magnitude is 2.42e+298"));
  EXPECT_FALSE(fs::exists(model));
  EXPECT_FALSE(fs::exists(png));
  // The same record in sensible units fits: the failure is the magnitude, not the shape.
  std::ofstream(csv) << scaled_output(test::slurp(FSMC_SOURCE_DIR "/scenarios/servo-step.csv"), 1.0);
  EXPECT_EQ(test::run_fuzzysmc("identify --data " + csv.string()).exit_code, 0);
}

// Issue 11, finding 8: Ceres' glog lines made the one line of a failed fit three.
TEST(IdentifyCommand, AFailedFitIsOneLineWithoutTheSolverSLog) {
  const test::ScratchFolder folder("identify-glog");
  const fs::path csv = folder / "big.csv";
  std::ofstream(csv) << test::slurp(FSMC_SOURCE_DIR "/scenarios/servo-step.csv");
  const auto r = test::run_fuzzysmc("identify --data " + csv.string() +
                                    " --max-iterations 1 --covariance ceres --a0 free --initial-state --robust cauchy");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, StartsWith("fuzzysmc: " + csv.string() + ": "));
}

struct BadCsv {
  const char* name;
  std::string (*edit)(std::string);  //!< turns the sample into the bad file
  const char* message;               //!< a regular expression the one line must contain
};

void PrintTo(const BadCsv& bad, std::ostream* os) { *os << bad.name; }

//! The sample with its data row `row` (0-based, after the header) replaced.
std::string replace_row(std::string text, std::size_t row, const std::string& replacement) {
  std::size_t start = text.find("t_s,u_v,y_rad\n") + 14;
  for (std::size_t i = 0; i < row; ++i) start = text.find('\n', start) + 1;
  return text.replace(start, text.find('\n', start) - start, replacement);
}

class IdentifyCommandBadCsv : public ::testing::TestWithParam<BadCsv> {};

TEST_P(IdentifyCommandBadCsv, FailsWithOneLineNamingFileLineAndColumnExitTwoAndNoOutput) {
  const test::ScratchFolder folder(std::string("identify-") + GetParam().name);
  const fs::path csv = folder / "bad.csv", model = folder / "model.yaml";
  std::ofstream(csv) << GetParam().edit(test::slurp(FSMC_SOURCE_DIR "/scenarios/servo-step.csv"));
  const auto r = test::run_fuzzysmc("identify --data " + csv.string() + " --out " + model.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, StartsWith("fuzzysmc: " + csv.string() + ":"));
  EXPECT_THAT(r.err, ContainsRegex(GetParam().message));
  EXPECT_FALSE(fs::exists(model));
}

// The sample's header is line 5; data row k is line k + 6.
INSTANTIATE_TEST_SUITE_P(
    Files, IdentifyCommandBadCsv,
    ::testing::Values(
        BadCsv{"non_numeric", [](std::string s) { return replace_row(s, 100, "0.1,1,twelve"); },
               R"(bad\.csv:106: column 'y' \(field 3\): expected a number, got 'twelve')"},
        BadCsv{"nan", [](std::string s) { return replace_row(s, 7, "0.007,nan,0"); },
               R"(bad\.csv:13: column 'u' \(field 2\): expected a finite number)"},
        BadCsv{"inf", [](std::string s) { return replace_row(s, 8, "0.008,0,inf"); },
               R"(bad\.csv:14: column 'y' \(field 3\): expected a finite number)"},
        BadCsv{"time_not_increasing", [](std::string s) { return replace_row(s, 500, "0.499,1,0.012"); },
               R"(bad\.csv:506: column 't' \(field 1\): time must increase strictly)"},
        BadCsv{"too_few_samples", [](std::string s) { return s.substr(0, s.find("0.04,")); },
               R"(bad\.csv:45: only 40 samples, at least 50)"},
        // Issue 11, finding 3: an all-zero output "fitted" b0 = 0.0027 and exited 0.
        BadCsv{"constant_output",
               [](std::string s) { return scaled_output(s, 0.0); },
               R"(bad\.csv: column 'y': the output does not vary \(every sample is 0\): there is nothing to fit)"},
        BadCsv{"missing_column", [](std::string s) { return s.replace(s.find("t_s,u_v,y_rad"), 13, "t_s,u_v,theta"); },
               R"(bad\.csv:5: header: missing column 'y' \(or 'y_rad'\))"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(IdentifyCommand, RejectsBadOptions) {
  auto r = test::run_fuzzysmc("identify --data scenarios/servo-step.csv --robust l1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--robust"));
  r = test::run_fuzzysmc("identify --data scenarios/servo-step.csv --a0 fixed");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--a0"));
  r = test::run_fuzzysmc("identify --data scenarios/servo-step.csv --design");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("exclude one another"));
  r = test::run_fuzzysmc("identify --data scenarios/servo-step.csv --motor scenarios/paper.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--guess"));
  r = test::run_fuzzysmc("identify --design --out /tmp/never.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--out and --plot are for a fit"));
  EXPECT_FALSE(fs::exists("/tmp/never.yaml"));
  r = test::run_fuzzysmc("identify --data no-such.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("no-such.csv"));
  // Issue 20: both were accepted without a word, one of them silently ignored.
  r = test::run_fuzzysmc("identify --design --noise-percent 1 --noise-rad 0.1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--noise-percent and --noise-rad exclude one another"));
  // Issue 20: --max-delay in milliseconds as well as samples (an irregular record's samples vary).
  r = test::run_fuzzysmc("identify --data scenarios/servo-step.csv --delay --max-delay-ms 5000");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--max-delay-ms 5000: 5000 samples of this record's mean step (1 ms), above the fit's "
                               "limit of 1000"));
  r = test::run_fuzzysmc("identify --data scenarios/servo-step.csv --delay --max-delay 3 --max-delay-ms 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--max-delay and --max-delay-ms exclude one another"));
  r = test::run_fuzzysmc("identify --json --data scenarios/servo-step.csv --delay --max-delay-ms 3.5");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// Issue 20: --structure auto --initial-state on a 62 MiB record ran 111 s without a word. Above
// 200 000 samples (or with --progress) each candidate is announced on stderr with the time left.
TEST(IdentifyCommand, ALongFitSaysWhatItIsDoingOnStderrAndQuietOnesSayNothing) {
  const auto quiet = test::run_fuzzysmc("identify --data scenarios/servo-step.csv --structure auto");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_TRUE(quiet.err.empty()) << quiet.err;
  const auto told = test::run_fuzzysmc("identify --data scenarios/servo-step.csv --structure auto --progress");
  ASSERT_EQ(told.exit_code, 0) << told.err;
  const auto without_timing = [](std::string text) {  // the solver's wall time differs from run to run
    const auto at = text.find("  solver: ");
    return at == std::string::npos ? text : text.erase(at, text.find('\n', at) - at);
  };
  EXPECT_EQ(without_timing(told.out), without_timing(quiet.out)) << "progress changes no result";
  EXPECT_THAT(quiet.out, Not(HasSubstr("Nyquist"))) << "the lift's own pole is no fitted pole";
  EXPECT_THAT(told.err, HasSubstr("identify: fitting every structure to 1001 samples of scenarios/servo-step.csv\n"));
  EXPECT_THAT(told.err, HasSubstr("identify: first (1 of 6)\n"));
  EXPECT_THAT(told.err, ::testing::ContainsRegex("identify: third \\+ delay \\(6 of 6\\), about [0-9]+ s left"));
}

}  // namespace
}  // namespace fsmc
