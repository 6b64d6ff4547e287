// `fuzzysmc export`: the rule base as FLL and FIS (golden files), the refusals, and the C export
// of every controller kind compiled by the system's C compiler and checked against the C++ law.
//
// The golden files tests/cli/golden/fuzzy.fll and fuzzy.fis are REGRESSION PINS: our own output
// for tests/cli/golden/gains.yaml, checked by eye against the formats and loaded by fuzzylite
// (tests/io/test_fuzzylite_agreement.cpp holds the same rule base against fuzzylite's output).
// A change that alters them must say why; regenerate with
//   build/fuzzysmc export --gains tests/cli/golden/gains.yaml --controller fuzzy --format fll
//       --out tests/cli/golden/fuzzy.fll
// (and --format fis). The C export is checked against independent references: the C++ controller
// (each vector re-evaluated here) and the compiled C.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "fsmc/core/scenario.hpp"
#include "fsmc/io/gains_yaml.hpp"
#include "fsmc/io/scenario_yaml.hpp"

namespace fsmc {
namespace {

namespace fs = std::filesystem;
using test::run_fuzzysmc;
using test::slurp;

const std::string gains_file = "tests/cli/golden/gains.yaml";

TEST(ExportRuleBase, FllIsTheGoldenFile) {
  const test::ScratchFolder scratch("export-fll");
  const auto r = run_fuzzysmc("export --gains " + gains_file + " --controller fuzzy --format fll --out " + (scratch / "f.fll").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(scratch / "f.fll"), slurp(FSMC_SOURCE_DIR "/tests/cli/golden/fuzzy.fll"));
}

TEST(ExportRuleBase, FisIsTheGoldenFile) {
  const test::ScratchFolder scratch("export-fis");
  const auto r = run_fuzzysmc("export --gains " + gains_file + " --controller fuzzy --format fis --out " + (scratch / "f.fis").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(scratch / "f.fis"), slurp(FSMC_SOURCE_DIR "/tests/cli/golden/fuzzy.fis"));
}

//! A refusal: exit 2, one line on stderr containing `expected`, and no output.
void expect_refused(const std::string& arguments, const fs::path& out, const std::string& expected) {
  const auto r = run_fuzzysmc(arguments);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, ::testing::HasSubstr(expected));
  EXPECT_FALSE(fs::exists(out)) << arguments;
}

TEST(ExportRefusals, NameTheFileLineAndKeyAndWriteNothing) {
  const test::ScratchFolder scratch("export-refusals");
  std::string text = slurp(FSMC_SOURCE_DIR "/" + gains_file);
  const auto bad = scratch / "bad.yaml";
  std::ofstream(bad) << std::string(text).replace(text.find("input_scale: 0.37"), 17, "input_scale: -1");
  const auto out = scratch / "out.fll";
  expect_refused("export --gains " + bad.string() + " --controller fuzzy --format fll --out " + out.string(), out,
                 bad.string() + ":18: controllers.fuzzy.input_scale:");
  const auto zero = scratch / "zero.yaml";
  std::ofstream(zero) << std::string(text).replace(text.find("output_scale: 0.52"), 18, "output_scale: 0");
  expect_refused("export --gains " + zero.string() + " --controller fuzzy --format fis --out " + out.string(), out,
                 zero.string() + ":19: controllers.fuzzy.output_scale: must be > 0");
  expect_refused("export --gains " + gains_file + " --controller classic --format fll --out " + out.string(), out,
                 "only the fuzzy controller has a rule base");
  expect_refused("export --gains " + gains_file + " --format fll --out " + out.string(), out,
                 gains_file + ":4: controllers: holds the gains of " + std::to_string(all_controller_kinds.size()) +
                     " controllers: choose one with --controller");
  expect_refused("export --gains " + gains_file + " --controller fuzzy --format xml --out " + out.string(), out,
                 "--format: expected fll, fis or c, got 'xml'");
  const auto folder = scratch / "c";
  expect_refused("export --gains " + gains_file + " --controller pid --format c --name 9lives --out " + folder.string(),
                 folder, "--name: expected a C identifier");
  // Issue 20: an empty --name quietly became the default.
  expect_refused("export --gains " + gains_file + " --controller fuzzy --format fll --name '' --out " + out.string(), out,
                 "--name: expected a name, got ''");
  expect_refused("export --gains " + bad.string() + " --controller fuzzy --format c --out " + folder.string(), folder,
                 bad.string() + ":18: controllers.fuzzy.input_scale:");
}

// The golden gains are every registered law's: a law added without its block there fails here.
TEST(ExportGoldenGains, HoldEveryLaw) {
  for (const ControllerKind kind : all_controller_kinds) {
    ControllerGains gains;
    EXPECT_NO_THROW(io::load_gains(FSMC_SOURCE_DIR "/" + gains_file, gains, kind)) << kind;
  }
}

// ---- C ------------------------------------------------------------------------------------------

struct CCase {
  ControllerKind kind;
  bool single;
};

void PrintTo(const CCase& c, std::ostream* os) { *os << to_string(c.kind) << (c.single ? "_float" : "_double"); }

class ExportC : public ::testing::TestWithParam<CCase> {};

//! One line of NAME_vectors.txt.
struct Vector {
  ControlInput input;
  bool init = false;
  double u = 0.0;
  double scale = 0.0;
};

std::vector<Vector> read_vectors(const fs::path& file) {
  std::ifstream in(file);
  std::vector<Vector> v;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    Vector x;
    int init = 0;
    row >> x.input.state[0] >> x.input.state[1] >> x.input.state[2] >> x.input.reference.position >>
        x.input.reference.velocity >> x.input.reference.acceleration >> x.input.reference.jerk >> init >> x.u >> x.scale;
    x.init = init != 0;
    v.push_back(x);
  }
  return v;
}

TEST_P(ExportC, CompilesCleanlyAndMatchesTheCppLaw) {
  const CCase c = GetParam();
  const std::string kind(to_string(c.kind));
  const test::ScratchFolder scratch("export-c-" + kind + (c.single ? "-float" : "-double"));
  const auto folder = scratch / "out";
  const auto r = run_fuzzysmc("export --gains " + gains_file + " --controller " + kind + " --format c --out " +
                              folder.string() + (c.single ? " --precision float" : ""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string name = "fsmc_" + kind;
  for (const char* suffix : {".h", ".c", "_check.c", "_vectors.txt"}) ASSERT_TRUE(fs::exists(folder / (name + suffix)));

  // The vectors are the C++ law: re-evaluated here with the controller simulate would build.
  Scenario scenario = io::load_scenario(FSMC_SOURCE_DIR "/scenarios/paper.yaml");
  io::load_gains(FSMC_SOURCE_DIR "/" + gains_file, scenario.gains, c.kind);
  const auto controller = make_controller(c.kind, scenario);
  const std::vector<Vector> vectors = read_vectors(folder / (name + "_vectors.txt"));
  ASSERT_GE(vectors.size(), 10000u);
  for (const Vector& v : vectors) {
    if (v.init) controller->reset();
    ASSERT_EQ(controller->compute(v.input).u, v.u);
    ASSERT_GT(v.scale, 0.0);
  }

  // The generated code under the strictest flags, then its own check against those vectors.
  const std::string compile = "cd '" + folder.string() + "' && cc -std=c99 -Wall -Wextra -Werror -pedantic -O2 " + name +
                              ".c " + name + "_check.c -lm -o check 2>compile.txt";
  ASSERT_EQ(std::system(compile.c_str()), 0) << slurp(folder / "compile.txt");
  const std::string run = "cd '" + folder.string() + "' && ./check " + name + "_vectors.txt >check.txt 2>&1";
  const int status = std::system(run.c_str());
  const std::string report = slurp(folder / "check.txt");
  std::printf("%s", report.c_str());
  EXPECT_EQ(status, 0) << report;
  EXPECT_THAT(report, ::testing::HasSubstr(std::to_string(vectors.size()) + " vectors"));
}

// The README's 1 kHz interrupt example, against a generated header: it must compile as it is
// printed (the three functions it calls are the user's; declared here).
TEST(ExportCReadme, TheInterruptExampleCompiles) {
  const test::ScratchFolder scratch("export-c-readme");
  const auto folder = scratch / "out";
  const auto r = run_fuzzysmc("export --gains " + gains_file + " --controller fuzzy --format c --out " + folder.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string readme = slurp(FSMC_SOURCE_DIR "/README.md");
  const auto start = readme.find("```c\n#include \"fsmc_fuzzy.h\"");
  ASSERT_NE(start, std::string::npos) << "README.md has no C example";
  const auto end = readme.find("```", start + 4);
  ASSERT_NE(end, std::string::npos);
  std::ofstream(folder / "isr.c") << "#include \"fsmc_fuzzy.h\"\n"
                                     "void read_state(fsmc_fuzzy_real x[3]);\n"
                                     "void next_reference(fsmc_fuzzy_real r[4]);\n"
                                     "void write_command_volts(fsmc_fuzzy_real u);\n"
                                     "void timer_1khz_isr(void);\n"
                                  << readme.substr(start + 5, end - start - 5);
  const std::string compile = "cd '" + folder.string() +
                              "' && cc -std=c99 -Wall -Wextra -Werror -pedantic -c isr.c -o isr.o 2>compile.txt";
  EXPECT_EQ(std::system(compile.c_str()), 0) << slurp(folder / "compile.txt");
}

//! The laws whose C text holds an integrator (super-twisting's v, the PID's and others' integral).
std::vector<std::string> integrating_kinds() {
  std::vector<std::string> kinds;
  const CLawWriter writer(false, ThirdOrderPlant{}, 1e-3, 10.0);
  for_each_law([&]<ControllerKind K>(LawTag<K>) {
    if (Law<K>::c_text(writer, LawGains<K>{}).integrates) kinds.emplace_back(Law<K>::name);
  });
  return kinds;
}

// Without an actuator limit (u_max_v: .inf) the integrators run free: no limit constant and no
// clamp in the code, and still the C++ law's u.
TEST(ExportCUnlimited, IntegratorsWithoutALimitMatchTheCppLaw) {
  const test::ScratchFolder scratch("export-c-unlimited");
  const std::string scenario = test::variant_of_paper(scratch, "unlimited.yaml", {{"u_max_v: 10", "u_max_v: .inf"}});
  const std::vector<std::string> kinds = integrating_kinds();
  for (const char* known : {"super_twisting", "pid"})
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), known), kinds.end()) << known;
  for (const std::string& kind : kinds) {
    const auto folder = scratch / kind;
    const auto r = run_fuzzysmc(std::string("export --gains ") + gains_file + " --scenario " + scenario +
                                " --controller " + kind + " --format c --out " + folder.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string name = std::string("fsmc_") + kind;
    EXPECT_EQ(slurp(folder / (name + ".c")).find("U_MAX"), std::string::npos) << kind;
    EXPECT_THAT(slurp(folder / (name + ".h")), ::testing::HasSubstr("Actuator limit: none."));
    const std::string build = "cd '" + folder.string() + "' && cc -std=c99 -Wall -Wextra -Werror -pedantic " + name +
                              ".c " + name + "_check.c -lm -o check 2>compile.txt && ./check >check.txt 2>&1";
    EXPECT_EQ(std::system(build.c_str()), 0) << slurp(folder / "compile.txt") << slurp(folder / "check.txt");
  }
}

std::vector<CCase> every_kind_in_both_precisions() {
  std::vector<CCase> cases;
  for (const ControllerKind kind : all_controller_kinds)
    for (const bool single : {false, true}) cases.push_back({kind, single});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(EveryKind, ExportC, ::testing::ValuesIn(every_kind_in_both_precisions()),
                         [](const auto& test_info) {
                           return std::string(to_string(test_info.param.kind)) +
                                  (test_info.param.single ? "_float" : "_double");
                         });

}  // namespace
}  // namespace fsmc
