// `fuzzysmc identify --data` on records as people have them, made here from the closed-form
// response of a DC motor K/(s(tau s + 1)) (K = 2 rad/s per V, tau = 50 ms): from rest, a step
// U at t = 0 gives theta(t) = K U (t - tau (1 - e^(-t/tau))), and later steps add by
// superposition. Nothing of the toolkit's own simulation is used to make them.
//   encoder.csv  12 V from the first sample, an event-driven encoder log: one row per count
//                (1000 per revolution), at the instant the count changes, times in microseconds,
//                semicolon-separated with its own column names;
//   check.csv    6 V then -4 V at 0.3 s, logged at 500 Hz in the same format (for --validate);
//   speed.csv    the speed of the 12 V step in rpm.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace fsmc {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

constexpr double k_gain = 2.0, tau = 0.05, pi = 3.14159265358979323846, count = 2.0 * pi / 1000.0;

//! theta(t) for steps {time, level} applied in turn from rest.
double angle(double t, const std::vector<std::pair<double, double>>& steps) {
  double theta = 0.0, previous = 0.0;
  for (const auto& [at, level] : steps) {
    if (t <= at) break;
    const double s = t - at;
    theta += k_gain * (level - previous) * (s - tau * (1.0 - std::exp(-s / tau)));
    previous = level;
  }
  return theta;
}

struct Records {
  fs::path encoder, check, speed;
};

Records write_records(const test::ScratchFolder& folder) {
  Records r{folder / "encoder.csv", folder / "check.csv", folder / "speed.csv"};
  const std::vector<std::pair<double, double>> step = {{0.0, 12.0}};
  {
    // The instant of each count, by bisection on the (increasing) angle.
    std::ofstream out(r.encoder);
    out << "% hobby motor, 12 V step, encoder 1000 counts/rev\ntime_us;voltage;position\n0;12;0\n";
    double t_low = 0.0;
    for (int c = 1; c <= 1500; ++c) {
      double lo = t_low, hi = 2.0;
      for (int i = 0; i < 80; ++i) ((angle(0.5 * (lo + hi), step) < c * count) ? lo : hi) = 0.5 * (lo + hi);
      t_low = hi;
      out << std::llround(hi * 1e6) << ";12;" << c << "\n";
    }
  }
  {
    std::ofstream out(r.check);
    out << "time_us;voltage;position\n";
    const std::vector<std::pair<double, double>> steps = {{0.0, 6.0}, {0.3, -4.0}};
    for (int k = 0; k < 400; ++k) {
      const double t = 2e-3 * k;
      out << 2000 * k << ";" << (t < 0.3 ? 6 : -4) << ";" << std::llround(angle(t, steps) / count) << "\n";
    }
  }
  {
    std::ofstream out(r.speed);
    out << "t,u,y\n";
    for (int k = 0; k < 500; ++k) {
      const double t = 1e-3 * k;
      out << t << ",12," << k_gain * 12.0 * (1.0 - std::exp(-t / tau)) * 30.0 / pi << "\n";  // rad/s -> rpm
    }
  }
  return r;
}

const std::string encoder_format = " --columns t=time_us,u=voltage,y=position --units t=us,y=counts:1000";

TEST(IdentifyRecordsCommand, AnEventDrivenEncoderLogThatStartsAtTheStepIsFittedAndValidated) {
  const test::ScratchFolder folder("identify-encoder");
  const Records r = write_records(folder);
  const auto run = test::run_fuzzysmc("identify --data " + r.encoder.string() + encoder_format +
                                      " --structure first --validate " + r.check.string() + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["model"]["order"], "first");
  EXPECT_NEAR(j["model"]["a1"].get<double>(), 1.0 / tau, 0.01 / tau);  // a1 = 1/tau
  EXPECT_NEAR(j["combinations"][0]["value"].get<double>(), k_gain, 0.01 * k_gain);  // K = b0/a1
  EXPECT_EQ(j["uniformly_sampled"], false);
  EXPECT_EQ(j["initial_state_estimated"], false);
  ASSERT_EQ(j["validation"].size(), 1u);
  EXPECT_GT(j["validation"][0]["fit_percent"].get<double>(), 99.0);
  // The report says how the record was read and what was assumed.
  const auto text = test::run_fuzzysmc("identify --data " + r.encoder.string() + encoder_format +
                                       " --structure first --validate " + r.check.string());
  ASSERT_EQ(text.exit_code, 0) << text.err;
  for (const char* s : {"irregular", "initial state: at rest, u = 0 before the first sample", "units read: t in us",
                        "validation on " , "Given the structure, the record determines"})
    EXPECT_THAT(text.out, HasSubstr(s));
}

TEST(IdentifyRecordsCommand, StructureAutoTriesEveryCandidateAndPicksTheMotorsOwn) {
  const test::ScratchFolder folder("identify-auto");
  const Records r = write_records(folder);
  const fs::path png = folder / "fit.png";
  const auto run = test::run_fuzzysmc("identify --data " + r.encoder.string() + encoder_format +
                                      " --structure auto --validate " + r.check.string() + " --plot " + png.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("structures tried (--structure auto)"));
  EXPECT_THAT(run.out, HasSubstr("third + delay"));
  EXPECT_THAT(run.out, HasSubstr("no dead zone candidates: a dead zone cannot be told from the gain"));
  EXPECT_THAT(run.out, HasSubstr("chosen (*): first"));
  EXPECT_THAT(test::slurp(png), testing::StartsWith("\x89PNG"));
}

TEST(IdentifyRecordsCommand, ASpeedInRpmIsASpeedAndSaidOtherwiseIsRefused) {
  const test::ScratchFolder folder("identify-rpm");
  const Records r = write_records(folder);
  const auto run = test::run_fuzzysmc("identify --data " + r.speed.string() + " --units y=rpm --structure first --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["output"], "speed");
  EXPECT_NEAR(j["model"]["a1"].get<double>(), 1.0 / tau, 1e-3 / tau);
  EXPECT_NEAR(j["combinations"][0]["value"].get<double>(), k_gain, 1e-3 * k_gain);
  // Issue 20: the keys carry the unit of what was fitted; a speed's residual is in rad/s.
  EXPECT_TRUE(j.contains("residual_rms_rad_s") && j.contains("noise_std_rad_s")) << j.dump(1).substr(0, 2000);
  EXPECT_FALSE(j.contains("residual_rms_rad"));
  const auto contradiction = test::run_fuzzysmc("identify --data " + r.speed.string() + " --units y=rpm --output angle");
  EXPECT_EQ(contradiction.exit_code, 2);
  EXPECT_EQ(test::line_count(contradiction.err), 1u) << contradiction.err;
  EXPECT_THAT(contradiction.err, HasSubstr("--output angle contradicts --units y=rpm"));
  // The speed read as an angle fits badly, and the warning says why.
  const auto as_angle = test::run_fuzzysmc("identify --data " + r.speed.string() + " --structure first");
  ASSERT_EQ(as_angle.exit_code, 0) << as_angle.err;
  EXPECT_THAT(as_angle.out, HasSubstr("looks like a speed"));
}

TEST(IdentifyRecordsCommand, ABadCellOfAMappedColumnIsOneLineWithFileLineAndColumn) {
  const test::ScratchFolder folder("identify-mapped-bad");
  const Records r = write_records(folder);
  std::string text = test::slurp(r.check);
  text.replace(text.find("\n40000;"), 1, "\n40000;6;x\n");  // a row of three fields whose y is 'x'
  const fs::path bad = folder / "bad.csv", model = folder / "model.yaml";
  std::ofstream(bad) << text;
  const auto run = test::run_fuzzysmc("identify --data " + bad.string() + encoder_format + " --out " + model.string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(test::line_count(run.err), 1u) << run.err;
  EXPECT_THAT(run.err, testing::ContainsRegex(R"(bad\.csv:22: column 'y' \(field 3, 'position'\): expected a number, got 'x')"));
  EXPECT_FALSE(fs::exists(model));
  for (const char* option : {"--units y=furlongs", "--columns q=time", "--structure fourth", "--output torque"}) {
    const auto refused = test::run_fuzzysmc("identify --data " + r.speed.string() + " " + option);
    EXPECT_EQ(refused.exit_code, 2) << option;
    EXPECT_EQ(test::line_count(refused.err), 1u) << option << ": " << refused.err;
  }
}

// Issue 20: three PRBS runs of one motor gave b0 8 to 39 stated errors apart while each fit said
// it determined b0. With --validate each record is fitted alike and the spread is reported:
// here runs of the paper's motor whose inertia grows 15 % a run, beside runs that differ only in
// their noise. The velocity gain does not depend on the inertia, and is named as what repeats.
TEST(IdentifyRecordsCommand, ValidationRecordsAreFittedAlikeAndTheirSpreadIsReportedAndFlagged) {
  const test::ScratchFolder scratch("identify-across-records");
  const std::string paper = test::paper_yaml();
  const auto from = paper.find("motor:");
  const std::string motor = paper.substr(from, paper.find("\n\n", from) - from) + "\n";
  std::string same = "identify --json --data ", drifting = same;
  for (int run = 1; run <= 3; ++run) {
    std::string drifted = motor;
    drifted.replace(drifted.find("j_motor: 0.39"), 13, "j_motor: " + std::to_string(0.39 * (1.0 + 0.15 * (run - 1))));
    const fs::path m = scratch / ("m" + std::to_string(run) + ".yaml");
    std::ofstream(m) << drifted;
    const std::string s = (scratch / ("s" + std::to_string(run) + ".csv")).string();
    const std::string d = (scratch / ("d" + std::to_string(run) + ".csv")).string();
    const std::string seed = " --input prbs --noise-seed " + std::to_string(run);
    ASSERT_EQ(test::run_fuzzysmc("identify --make-sample " + s + seed).exit_code, 0);
    ASSERT_EQ(test::run_fuzzysmc("identify --make-sample " + d + seed + " --motor " + m.string()).exit_code, 0);
    same += (run == 1 ? "" : " --validate ") + s;
    drifting += (run == 1 ? "" : " --validate ") + d;
  }
  const auto quiet = test::run_fuzzysmc(same), moved = test::run_fuzzysmc(drifting);
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  ASSERT_EQ(moved.exit_code, 0) << moved.err;
  const auto q = nlohmann::json::parse(quiet.out)["across_records"], m = nlohmann::json::parse(moved.out)["across_records"];
  EXPECT_EQ(q["records"].size(), 3u);
  EXPECT_TRUE(q["all_agree"].get<bool>()) << q.dump(1);
  EXPECT_TRUE(q["warnings"].empty());
  EXPECT_FALSE(m["all_agree"].get<bool>()) << m.dump(1);
  for (const auto& quantity : m["quantities"]) {
    const std::string name = quantity["name"];
    EXPECT_EQ(quantity["values"].size(), 3u);
    if (name == "a1" || name == "b0") {
      EXPECT_FALSE(quantity["agrees"].get<bool>()) << name;
    }
    if (name.starts_with("velocity_gain")) {
      EXPECT_TRUE(quantity["agrees"].get<bool>()) << "independent of the inertia";
    }
  }
  ASSERT_EQ(m["warnings"].size(), 1u);
  EXPECT_THAT(m["warnings"][0].get<std::string>(), HasSubstr("those errors cover each record's noise only"));
  EXPECT_THAT(m["warnings"][0].get<std::string>(), HasSubstr("What repeats within its errors: "));
  // The text report shows the table and the warning.
  const auto text = test::run_fuzzysmc("identify " + drifting.substr(std::string("identify --json ").size()));
  EXPECT_THAT(text.out, HasSubstr("across 3 records fitted alike"));
  EXPECT_THAT(text.out, HasSubstr("DISAGREES"));
  EXPECT_THAT(text.out, HasSubstr("warning: Across the records"));
}

TEST(IdentifyRecordsCommand, RobustHelpNamesNoneAsTheDefaultAsTheSavedPlantDoes) {
  const auto help = test::run_fuzzysmc("identify --help");
  EXPECT_THAT(help.out, HasSubstr("none (the default) | huber (also --robust alone) | cauchy"));
  EXPECT_THAT(help.out, testing::Not(HasSubstr("cauchy | none [huber]")));
}

}  // namespace
}  // namespace fsmc
