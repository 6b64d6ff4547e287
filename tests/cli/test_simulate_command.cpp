#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace fsmc {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::StartsWith;
namespace fs = std::filesystem;

TEST(SimulateCommand, HelpListsItsOptions) {
  const auto r = test::run_fuzzysmc("simulate --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* option : {"--scenario", "--controller", "--gains", "--plant", "--out"})
    EXPECT_THAT(r.out, HasSubstr(option));
}

TEST(SimulateCommand, WritesTheTraceAndTheMetricsOfThePaperCase) {
  const test::ScratchFolder scratch("simulate");
  const fs::path out = scratch / "fuzzy";
  const auto r = test::run_fuzzysmc("simulate --scenario scenarios/paper.yaml --controller fuzzy --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("leg 3"));
  const auto metrics = nlohmann::json::parse(test::slurp(out / "metrics.json"));
  EXPECT_EQ(metrics["controller"], "fuzzy");
  ASSERT_EQ(metrics["legs"].size(), 3u);
  for (const auto& leg : metrics["legs"])
    for (const char* key : {"iae", "ise", "itae", "rms", "max_abs_error", "chattering", "energy", "peak_u"})
      EXPECT_TRUE(leg[key].is_number()) << key;
  EXPECT_TRUE(metrics["task_space_mm"]["max_abs_error"].is_number());

  // 11.5 s at 1 kHz: 11501 samples of three legs, plus the header.
  const std::string csv = test::slurp(out / "trace.csv");
  EXPECT_EQ(test::line_count(csv), 3u * 11501 + 1);
  EXPECT_THAT(csv, StartsWith("t_s,leg,theta_d_rad,theta_rad,e_rad,s,u_v,x_d_mm,y_d_mm,x_mm,y_mm\n"));
}

struct BadInput {
  const char* name;
  std::vector<test::Edit> edits;  //!< what turns paper.yaml into the bad file
  const char* message;            //!< a regular expression the one line must contain
};

void PrintTo(const BadInput& bad, std::ostream* os) { *os << bad.name; }

class SimulateCommandBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(SimulateCommandBadInput, FailsWithOneLineExitTwoAndNoOutput) {
  const BadInput& bad = GetParam();
  const test::ScratchFolder folder(bad.name);
  const std::string file = test::variant_of_paper(folder, "bad.yaml", bad.edits);
  const fs::path out = folder / "out";
  const auto r = test::run_fuzzysmc("simulate --scenario " + file + " --controller classic --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, ContainsRegex(bad.message));
  EXPECT_THAT(r.err, StartsWith("fuzzysmc: " + file + ":")) << "the message does not name the file";
  EXPECT_FALSE(fs::exists(out)) << "output written for a failed run";
}

INSTANTIATE_TEST_SUITE_P(
    Scenarios, SimulateCommandBadInput,
    ::testing::Values(
        BadInput{"missing_key", {{"    epsilon: 0.1\n    disturbance_bound: 2000\n  boundary", "    disturbance_bound: 2000\n  boundary"}},
                 R"(bad\.yaml:[0-9]+: controllers\.classic\.epsilon: missing key)"},
        BadInput{"mistyped_key", {{"    epsilon: 0.1\n    disturbance_bound: 2000\n  boundary", "    epsilom: 0.1\n    disturbance_bound: 2000\n  boundary"}},
                 R"(controllers\.classic\.epsilon: missing key \(is 'epsilom' a typo\?\))"},
        BadInput{"not_a_number", {{"k_pre: 88", "k_pre: eighty-eight"}},
                 R"(motor\.k_pre: expected a finite number > 0, got 'eighty-eight')"},
        BadInput{"nan", {{"k_pre: 88", "k_pre: .nan"}}, R"(motor\.k_pre: expected a finite number > 0)"},
        BadInput{"negative_link", {{"distal_mm: 244, elbow: 1}\n    - {base_mm: [433, 500]", "distal_mm: -244, elbow: 1}\n    - {base_mm: [433, 500]"}},
                 R"(geometry\.legs\[1\]\.distal_mm: expected a finite number > 0, got -244)"},
        BadInput{"unreachable", {{"end_mm: [300, 300]", "end_mm: [600, 300]"}}, R"(motion: leg 1 .*beyond its reach)"},
        BadInput{"c0_not_positive", {{"surface: {c0: 10000, c1: 200}", "surface: {c0: 0, c1: 200}"}},
                 R"(controllers\.classic\.surface\.c0: expected a finite number > 0, got 0)"},
        BadInput{"diverges", {{"    k: 0.2\n    epsilon: 0.1", "    k: 5\n    epsilon: 0.1"}, {"u_max_v: 10 ", "u_max_v: .inf "}},
                 R"(leg 1(:| diverged) .*at t = [0-9.]+ s)"},  // the mechanism truth loses the end point's reach
        BadInput{"malformed", {{"motion:\n", "motion: [\n"}}, R"(malformed YAML)"},
        // Issue 11, finding 6: repeated keys (first won), a second document (ignored), invalid
        // UTF-8 in name: (a raw json exception after the whole run).
        BadInput{"repeated_key", {{"name: paper\n", "name: paper\nname: again\n"}},
                 R"(bad\.yaml:[0-9]+: name: the key appears twice \(first at line [0-9]+\))"},
        BadInput{"repeated_controller", {{"controllers:\n", "controllers:\n  pid: {kp: 1, ki: 0, kd: 0}\n"}},
                 R"(controllers\.pid: the key appears twice)"},
        BadInput{"second_document", {{"name: paper\n", "name: paper\n---\nname: other\n"}},
                 R"(bad\.yaml:[0-9]+: a second YAML document)"},
        BadInput{"invalid_utf8_name", {{"name: paper", "name: \"pa\xffper\""}},
                 R"(:[0-9]+: expected UTF-8 text, got the byte 0xFF \(save the file as UTF-8\))"},
        // Issue 11, finding 8: a 1e308 motor value blamed plant.a1, a key not in the file, and a
        // missing k_i was "is 'k_a' a typo?" though k_a is spelt right.
        BadInput{"huge_motor_value", {{"k_pre: 88", "k_pre: 1e308"}}, R"(bad\.yaml:[0-9]+: motor: its values give no finite plant)"},
        BadInput{"missing_key_beside_a_near_one", {{"  k_i: 2.2                        # current feedback gain\n", ""}},
                 R"(motor\.k_i: missing key[[:space:]]*$)"}),
    [](const auto& p) { return std::string(p.param.name); });

// Issue 11, finding 6: a gains file for another controller, or `controllers: {}`, was silently
// ignored (the scenario's gains ran).
TEST(SimulateCommand, AGainsFileMustHoldTheControllerItIsGivenFor) {
  const test::ScratchFolder scratch("simulate-gains-for");
  std::ofstream(scratch / "pid.yaml") << "controllers:\n  pid: {kp: 1, ki: 0, kd: 0}\n";
  std::ofstream(scratch / "none.yaml") << "controllers: {}\n";
  for (const char* file : {"pid.yaml", "none.yaml"}) {
    const auto r = test::run_fuzzysmc("simulate --controller fuzzy --gains " + (scratch / file).string() + " --out " +
                                      (scratch / "out").string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
    EXPECT_THAT(r.err, HasSubstr(std::string(file) + ":"));
    EXPECT_THAT(r.err, HasSubstr(": controllers: holds no gains for the fuzzy controller"));
  }
  const auto r = test::run_fuzzysmc("simulate --quiet --controller pid --gains " + (scratch / "pid.yaml").string() +
                                    " --out " + (scratch / "out").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(SimulateCommand, RejectsAnUnknownControllerAndAMissingFile) {
  auto r = test::run_fuzzysmc("simulate --controller smc --out /tmp/never");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--controller"));
  r = test::run_fuzzysmc("simulate --scenario nonexistent.yaml --out /tmp/never");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("nonexistent.yaml"));
  EXPECT_FALSE(fs::exists("/tmp/never"));
}

// Issue 20: a run that failed with the plant of --plant blamed scenarios/paper.yaml alone.
TEST(SimulateCommand, ARunThatFailsNamesTheFilesThatMadeItsModel) {
  const test::ScratchFolder scratch("simulate-blame");
  std::ofstream(scratch / "tiny.yaml") << "plant: {a0: 0, a1: 121076, a2: 476.7, b0: 1e-296}\n";
  const auto r = test::run_fuzzysmc("simulate --quiet --controller classic --plant " + (scratch / "tiny.yaml").string() +
                                    " --out " + (scratch / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, HasSubstr("scenarios/paper.yaml, the plant of " + (scratch / "tiny.yaml").string() + ": "));
  EXPECT_FALSE(fs::exists(scratch / "out"));
}

TEST(SimulateCommand, AZeroTraceStrideIsRefusedInOneLine) {
  const test::ScratchFolder scratch("simulate-stride");
  const fs::path out = scratch / "out";
  const auto r = test::run_fuzzysmc("simulate --trace-every 0 --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--trace-every: Value 0 not in range 1 to 1000000000"));
  EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// One servo axis, the README's first scenario: the table, trace.csv and metrics.json are the
// axis's own (no end point). A move faster than the actuator can follow still runs, with one
// warning line that names the axis and the time.
TEST(SimulateCommand, RunsOneIndependentAxisAndWarnsOfAReferenceBeyondTheActuator) {
  const test::ScratchFolder scratch("simulate-axis");
  const std::string one_axis = FSMC_SOURCE_DIR "/scenarios/one-axis.yaml";
  const auto r = test::run_fuzzysmc("simulate --scenario " + one_axis + " --controller classic --out " +
                                    (scratch / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_THAT(r.out, HasSubstr("axis 1 "));
  EXPECT_THAT(test::slurp(scratch / "o" / "trace.csv"), StartsWith("t_s,axis,theta_d_rad,theta_rad,e_rad,s,u_v\n0,1,"));
  const auto metrics = nlohmann::json::parse(test::slurp(scratch / "o" / "metrics.json"));
  EXPECT_EQ(metrics["legs"].size(), 1u);
  EXPECT_FALSE(metrics.contains("task_space_mm"));
  std::string fast = test::slurp(one_axis);
  fast.replace(fast.find("end: [0.2]"), 10, "end: [2.0]");
  std::ofstream(scratch / "fast.yaml") << fast;
  const auto f = test::run_fuzzysmc("simulate --scenario " + (scratch / "fast.yaml").string() + " --out " +
                                    (scratch / "f").string());
  EXPECT_EQ(f.exit_code, 0) << f.err;
  EXPECT_THAT(f.err, ContainsRegex("^warning: .*fast.yaml: motion: axis 1 needs \\|u\\| = [0-9.]+ V at t = [0-9.]+ s"));
  EXPECT_EQ(test::line_count(f.err), 1u) << f.err;
}

// A record of a 12-bit encoder (4096 counts per revolution, at 1 kHz) of the 0.2 rad minimum-jerk
// move: interpolated, its counts become jerk of about q / h^3 = 1.5e6 rad/s^3, which the paper's
// servo cannot give (a warning that says what to state); smoothed to the stated quantum, the run
// follows it within a few counts and warns of nothing.
TEST(SimulateCommand, FollowsARecordedReferenceSmoothedToTheQuantumItStates) {
  const test::ScratchFolder scratch("simulate-recorded");
  std::string record = "# 12-bit encoder, counts\nt_ms,position\n";
  for (int k = 0; k <= 3000; ++k) {
    const double s = std::clamp((k - 500) / 2000.0, 0.0, 1.0);
    const double y = 0.2 * (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5));
    record += std::to_string(k) + "," + std::to_string(static_cast<long>(std::lround(y * 4096.0 / (2.0 * 3.141592653589793)))) + "\n";
  }
  std::ofstream(scratch / "move.csv") << record;
  std::string yaml = test::slurp(FSMC_SOURCE_DIR "/scenarios/one-axis.yaml");
  const auto at = yaml.find("motion:");
  yaml.replace(at, yaml.find("\n\n", at) - at,
               "motion: {file: move.csv, columns: \"t=t_ms,y=position\", units: \"t=ms,y=counts:4096\"}");
  std::ofstream(scratch / "raw.yaml") << yaml;
  const auto raw = test::run_fuzzysmc("simulate --scenario " + (scratch / "raw.yaml").string() + " --out " + (scratch / "r").string());
  EXPECT_EQ(raw.exit_code, 0) << raw.err;
  EXPECT_THAT(raw.err, ContainsRegex("^warning: .*raw.yaml: motion: axis 1 needs \\|u\\| = [0-9.e+]+ V at t = [0-9.]+ s"));
  EXPECT_THAT(raw.err, HasSubstr("give motion.quantum or motion.noise_rms"));

  yaml.replace(yaml.find("}", yaml.find("motion:")), 1, ", quantum: 1}");
  std::ofstream(scratch / "smooth.yaml") << yaml;
  const auto smooth = test::run_fuzzysmc("simulate --scenario " + (scratch / "smooth.yaml").string() + " --controller fuzzy --out " +
                                         (scratch / "s").string());
  ASSERT_EQ(smooth.exit_code, 0) << smooth.err;
  EXPECT_EQ(smooth.err, "");
  // Against the same move in closed form (one-axis.yaml's, with the record's rests of 0.5 s): the
  // smoothed record is followed as closely, within half as much again.
  std::string closed = test::slurp(FSMC_SOURCE_DIR "/scenarios/one-axis.yaml");
  closed.replace(closed.find("rest_before_s: 0.2"), 18, "rest_before_s: 0.5");
  std::ofstream(scratch / "closed.yaml") << closed;
  const auto exact = test::run_fuzzysmc("simulate --scenario " + (scratch / "closed.yaml").string() + " --controller fuzzy --out " +
                                        (scratch / "c").string());
  ASSERT_EQ(exact.exit_code, 0) << exact.err;
  const auto error_of = [&](const char* run) {
    return nlohmann::json::parse(test::slurp(scratch / run / "metrics.json"))["legs"][0]["max_abs_error"].get<double>();
  };
  EXPECT_LT(error_of("s"), 1.5 * error_of("c"));
}

}  // namespace
}  // namespace fsmc
