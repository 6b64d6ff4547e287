// Every command's output folder follows one policy (io/output_folder.hpp): what a user had is never
// deleted, a second run into the same folder is refused, and refusals cost nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "cli_runner.hpp"

namespace fsmc {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

using test::tree_of;

//! A folder as the user had it: the scenario they run and a note of their own.
fs::path users_folder(const fs::path& scratch) {
  const fs::path d = scratch / "d";
  fs::create_directories(d);
  fs::copy_file(FSMC_SOURCE_DIR "/scenarios/paper.yaml", d / "paper.yaml");
  std::ofstream(d / "notes.txt") << "precious\n";
  return d;
}

struct Command {
  const char* name;
  std::string arguments;  //!< without --out
};

void PrintTo(const Command& c, std::ostream* os) { *os << c.name; }

class EveryCommand : public ::testing::TestWithParam<Command> {};

// Issue 11, finding 1: `benchmark --out d` with d holding the scenario and notes.txt exited 0 and
// both were gone; `--out afile` replaced a file by a folder; `--out .` emptied the current folder.
TEST_P(EveryCommand, RefusesAFolderItDidNotWriteAFileAndTheInputsFolderAtOnce) {
  const test::ScratchFolder scratch(std::string("policy-") + GetParam().name);
  const fs::path d = users_folder(scratch);
  std::ofstream(scratch / "afile") << "a file\n";
  const std::string scenario = " --scenario " + (d / "paper.yaml").string();
  const auto before = tree_of(scratch);
  for (const auto& [out, why] : std::map<std::string, std::string>{{d.string(), "holds the input"},
                                                                    {(scratch / "afile").string(), "is a file"},
                                                                    {".", "is the current folder"}}) {
    const auto r = test::run_fuzzysmc(GetParam().arguments + scenario + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << out;
    EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
    EXPECT_THAT(r.err, StartsWith("fuzzysmc: --out '" + out + "': " + why)) << r.err;
  }
  EXPECT_EQ(tree_of(scratch), before) << "a refusal touches nothing";
  // A folder of the user's that is not an input's: refused because fuzzysmc did not write it.
  fs::create_directories(scratch / "mine");
  std::ofstream(scratch / "mine" / "thesis.tex") << "\\chapter{}\n";
  const auto mine_before = tree_of(scratch);
  const auto r = test::run_fuzzysmc(GetParam().arguments + scenario + " --out " + (scratch / "mine").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("was not written by fuzzysmc"));
  EXPECT_EQ(tree_of(scratch), mine_before);
}

// Issue 11, finding 2: two runs into one folder both exited 0, the last one winning.
TEST_P(EveryCommand, ASecondRunIntoTheSameFolderFailsAtOnceWithOneLine) {
  const test::ScratchFolder scratch(std::string("policy-lock-") + GetParam().name);
  // The test holds the lock as a first run would.
  const fs::path lock = scratch / ".result.fuzzysmc-lock";
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  ASSERT_EQ(::write(fd, "4242\n", 5), 5);
  const auto r = test::run_fuzzysmc(GetParam().arguments + " --out " + (scratch / "result").string());
  ::close(fd);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, HasSubstr("another fuzzysmc run (pid 4242) is writing this folder"));
  EXPECT_FALSE(fs::exists(scratch / "result"));
}

TEST_P(EveryCommand, AnEmptyOutIsRefusedBeforeTheRun) {
  const auto r = test::run_fuzzysmc(GetParam().arguments + " --out ''");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--out: expected a folder name, got ''"));
}

INSTANTIATE_TEST_SUITE_P(
    Commands, EveryCommand,
    ::testing::Values(Command{"simulate", "simulate --quiet --controller classic"},
                      Command{"tune", "tune --quiet --controller classic --max-evals 4 --global none"},
                      Command{"benchmark", "benchmark --quick --quiet"},
                      Command{"export", "export --format c --controller classic --gains tests/cli/golden/gains.yaml"}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(OutputPolicy, ARunReplacesAFolderFuzzysmcWroteWholeAndLeavesNothingBeside) {
  const test::ScratchFolder scratch("policy-replace");
  const fs::path out = scratch / "result";
  ASSERT_EQ(test::run_fuzzysmc("simulate --quiet --controller classic --out " + out.string()).exit_code, 0);
  const auto r = test::run_fuzzysmc("simulate --quiet --controller fuzzy --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(test::slurp(out / "metrics.json"), HasSubstr("\"controller\": \"fuzzy\""));
  std::vector<std::string> beside;
  for (const auto& entry : fs::directory_iterator(scratch)) beside.push_back(entry.path().filename().string());
  EXPECT_EQ(beside, std::vector<std::string>{"result"}) << "no staging folder, no lock file";
}

// Issue 20: a run removes only what its marker lists; a file a user added to a result is theirs.
TEST(OutputPolicy, AFolderFuzzysmcWroteThatAUserAddedToIsRefusedAndKept) {
  const test::ScratchFolder scratch("policy-added");
  const fs::path out = scratch / "result";
  ASSERT_EQ(test::run_fuzzysmc("simulate --quiet --controller classic --out " + out.string()).exit_code, 0);
  std::ofstream(out / "notes.txt") << "mine\n";
  const auto before = tree_of(scratch);
  const auto r = test::run_fuzzysmc("simulate --quiet --controller fuzzy --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, HasSubstr("holds notes.txt, which fuzzysmc did not write"));
  EXPECT_EQ(tree_of(scratch), before);
}

// Issue 20: `identify --data run1.csv --validate run2.csv --out run2.csv` replaced the measured
// validation record with the plant YAML (exit 0), and `--plot run2.csv` turned it into a PNG.
TEST(OutputPolicy, IdentifyNeverWritesOverAnyOfItsInputsNorOneOutputOverAnother) {
  const test::ScratchFolder scratch("policy-identify-inputs");
  const std::string data = FSMC_SOURCE_DIR "/scenarios/servo-step.csv";
  fs::copy_file(data, scratch / "run2.csv");
  fs::copy_file(FSMC_SOURCE_DIR "/scenarios/paper.yaml", scratch / "motor.yaml");
  fs::create_symlink(scratch / "run2.csv", scratch / "link.csv");
  fs::create_hard_link(scratch / "run2.csv", scratch / "hard.csv");
  std::ofstream(scratch / "plant.yaml") << "old\n";
  const std::string run2 = (scratch / "run2.csv").string(), plant = (scratch / "plant.yaml").string();
  const auto before = tree_of(scratch);
  for (const auto& [arguments, why] : std::vector<std::pair<std::string, std::string>>{
           {"--data " + data + " --validate " + run2 + " --out " + run2, "--out '" + run2 + "': is an input of this run"},
           {"--data " + data + " --validate " + run2 + " --plot " + run2, "--plot '" + run2 + "': is an input"},
           {"--data " + data + " --validate " + run2 + " --out " + (scratch / "link.csv").string(), "is an input"},
           {"--data " + data + " --validate " + run2 + " --out " + (scratch / "hard.csv").string(), "is an input"},
           {"--data " + data + " --out " + plant + " --plot " + plant, "--plot '" + plant + "': is also the --out file"},
           {"--data " + data + " --out " + plant + " --plot " + (scratch / "." / "plant.yaml").string(),
            "is also the --out file"},
           {"--motor " + (scratch / "motor.yaml").string() + " --out " + (scratch / "motor.yaml").string(), "is an input"},
           {"--data " + data + " --guess " + plant + " --out " + plant, "is an input"}}) {
    const auto r = test::run_fuzzysmc("identify " + arguments);
    EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.err;
    EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
    EXPECT_THAT(r.err, HasSubstr(why)) << arguments;
  }
  EXPECT_EQ(tree_of(scratch), before) << "every input as it was, and nothing written";
}

TEST(OutputPolicy, IdentifyReplacesItsFilesButRefusesAFolderADeviceAndItsInput) {
  const test::ScratchFolder scratch("policy-identify");
  const std::string data = FSMC_SOURCE_DIR "/scenarios/servo-step.csv";
  for (const auto& [arguments, why] : std::map<std::string, std::string>{
           {"--out " + scratch.string(), "--out '" + scratch.string() + "': is a folder"},
           {"--out /dev/null", "--out '/dev/null': is not a regular file"},
           {"--plot " + data, "--plot '" + data + "': is an input of this run"}}) {
    const auto r = test::run_fuzzysmc("identify --data " + data + " " + arguments);
    EXPECT_EQ(r.exit_code, 2) << arguments;
    EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
    EXPECT_THAT(r.err, HasSubstr(why));
  }
  std::ofstream(scratch / "plant.yaml") << "old\n";
  const auto r = test::run_fuzzysmc("identify --data " + data + " --out " + (scratch / "plant.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(test::slurp(scratch / "plant.yaml"), HasSubstr("plant: {"));
  EXPECT_EQ(tree_of(scratch).size(), 1u) << "no temporary left";
}

// Issue 11, finding 5: gnuplot was started through `sh -c` with $TMPDIR in the command line.
TEST(OutputPolicy, APlotRunsNothingThatTheTemporaryFolderSNameSays) {
  const test::ScratchFolder scratch("policy-tmpdir");
  const fs::path tmpdir = scratch / "u$(touch PWNED)`touch PWNED2`";
  fs::create_directories(tmpdir);
  const auto r = test::run_fuzzysmc_in(scratch, "TMPDIR='" + tmpdir.string() + "'",
                                       "identify --data " FSMC_SOURCE_DIR "/scenarios/servo-step.csv --plot p.png");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(scratch / "p.png"));
  EXPECT_FALSE(fs::exists(scratch / "PWNED"));
  EXPECT_FALSE(fs::exists(scratch / "PWNED2"));
  EXPECT_TRUE(fs::is_empty(tmpdir)) << "the plot's scratch folder is gone";
}

// Issue 20: a TMPDIR that is no folder gave the raw "filesystem error: temp_directory_path", after the fit.
TEST(OutputPolicy, ATemporaryFolderThatCannotBeUsedIsNamedBeforeAnyWork) {
  const test::ScratchFolder scratch("policy-bad-tmpdir");
  std::ofstream(scratch / "afile") << "x\n";
  for (const std::string& tmpdir : {(scratch / "missing").string(), (scratch / "afile").string()}) {
    const auto r = test::run_fuzzysmc_in(scratch, "TMPDIR='" + tmpdir + "'",
                                         "identify --data " FSMC_SOURCE_DIR "/scenarios/servo-step.csv --plot p.png");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
    EXPECT_THAT(r.err, StartsWith("fuzzysmc: TMPDIR '" + tmpdir + "': "));
    EXPECT_THAT(r.err, HasSubstr("set TMPDIR to a folder you can write"));
    EXPECT_TRUE(r.out.empty()) << "refused before the fit";
    EXPECT_FALSE(fs::exists(scratch / "p.png"));
  }
}

}  // namespace
}  // namespace fsmc
