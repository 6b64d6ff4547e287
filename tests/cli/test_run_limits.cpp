// Issue 11, finding 4: no limits. `sample_time_s: 1.15e-7` ran 206 s to 15.6 GB and died with
// bad_alloc (exit 1); `--scenario /dev/zero` read 4 GB; a FIFO blocked forever; a 50 MB YAML took
// 40 s and 3.3 GB before its error; `identify --design --duration-s 1e6` passed 6.5 GB. Each is
// now refused at once (exit 2, one line, with its estimate), and --help states the limits.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>
#include <string>

#include "cli_runner.hpp"

namespace fsmc {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

void expect_refused(const test::CommandResult& r, const std::string& message) {
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, HasSubstr(message));
}

TEST(RunLimits, ASimulationBeyondTheSampleLimitIsRefusedWithItsEstimate) {
  const test::ScratchFolder scratch("limit-samples");
  const std::string file = test::variant_of_paper(scratch, "fast.yaml", {{"sample_time_s: 0.001", "sample_time_s: 1.15e-7"}});
  for (const char* command : {"simulate", "tune --max-evals 2", "benchmark --quick"}) {
    const auto r = test::run_fuzzysmc(std::string(command) + " --scenario " + file + " --out " + (scratch / "out").string());
    expect_refused(r, file + ": simulation: 1e+08 samples (11.5 s at 1.15e-07 s), above the limit of 10 million samples");
    EXPECT_FALSE(fs::exists(scratch / "out")) << command;
  }
}

TEST(RunLimits, ASimulationBeyondTheMemoryLimitIsRefusedAndSaysWhatHelps) {
  const test::ScratchFolder scratch("limit-memory");
  // 3000 s at 1 kHz: 3 million samples, about 3.5 GB with every sample in trace.csv (1.2 GB of
  // them in memory): fewer written samples bring it under the limit.
  const std::string file = test::variant_of_paper(scratch, "long.yaml", {{"duration_s: 10", "duration_s: 3000"}});
  expect_refused(test::run_fuzzysmc("simulate --scenario " + file + " --out " + (scratch / "out").string()),
                 "need about 3.54 GB of memory, above the limit of 2 GB per run (a larger --trace-every writes fewer "
                 "samples to trace.csv)");
  // Issue 20: 9000 s keeps 3.6 GB in memory however few samples are written; the advice was
  // --trace-every, which cannot help.
  const std::string longer = test::variant_of_paper(scratch, "longer.yaml", {{"duration_s: 10", "duration_s: 9000"}});
  expect_refused(test::run_fuzzysmc("simulate --trace-every 1000 --scenario " + longer + " --out " + (scratch / "out").string()),
                 "above the limit of 2 GB per run (about 400 bytes a sample are kept in memory: a shorter motion or a "
                 "longer simulation.sample_time_s reduces them)");
}

TEST(RunLimits, AnExperimentBeyondTheSampleLimitIsRefused) {
  expect_refused(test::run_fuzzysmc("identify --design --duration-s 1e6"),
                 "--duration-s, --sample-rate-hz: the experiment has 1e+09 samples");
}

TEST(RunLimits, InputsThatAreNotRegularFilesOrTooLargeAreRefusedAtOnce) {
  const test::ScratchFolder scratch("limit-inputs");
  ASSERT_EQ(::mkfifo((scratch / "fifo.yaml").c_str(), 0600), 0);
  {
    std::ofstream big(scratch / "big.yaml", std::ios::binary);
    big.seekp(50 << 20);
    big.put('\n');
  }
  for (const std::string& input : {std::string("/dev/zero"), (scratch / "fifo.yaml").string()})
    expect_refused(test::run_fuzzysmc("simulate --scenario " + input + " --out " + (scratch / "out").string()),
                   input + ": not a regular file");
  expect_refused(test::run_fuzzysmc("simulate --scenario " + (scratch / "big.yaml").string() + " --out " +
                                    (scratch / "out").string()),
                 "big.yaml: the file is 50.0 MB, above the limit of 4.0 MB");
  expect_refused(test::run_fuzzysmc("identify --data /dev/zero"), "/dev/zero: not a regular file");
}

TEST(RunLimits, EveryCommandStatesTheLimitsInItsHelp) {
  for (const char* command : {"simulate", "tune", "identify", "benchmark"}) {
    const auto r = test::run_fuzzysmc(std::string(command) + " --help");
    EXPECT_THAT(r.out, HasSubstr("10 million")) << command;
    EXPECT_THAT(r.out, HasSubstr("64 MB")) << command;
  }
}

}  // namespace
}  // namespace fsmc
