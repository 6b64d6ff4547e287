// Issue 11, finding 7: numeric flags out of range were replaced by defaults without a word
// (`--duration-s -1|0|nan` wrote the default record), `--noise-percent nan|1e308` was accepted,
// `--seed -1` and `--seed 99999999999999999999` became 2^64 - 1, and `--threads -1` blamed
// `--weights`. Each is now one line naming the flag and its range, exit 2, before any work.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "cli_runner.hpp"

namespace fsmc {
namespace {

namespace fs = std::filesystem;
using ::testing::StartsWith;

struct BadFlag {
  const char* name;
  std::string arguments;  //!< the command and the bad flag
  std::string message;    //!< what stderr starts with after "fuzzysmc: "
};

void PrintTo(const BadFlag& b, std::ostream* os) { *os << b.name; }

class FlagRange : public ::testing::TestWithParam<BadFlag> {};

TEST_P(FlagRange, IsRefusedWithOneLineNamingTheFlagAndNothingIsWritten) {
  const test::ScratchFolder scratch(std::string("flag-") + GetParam().name);
  const fs::path out = scratch / "out";
  const std::string arguments = GetParam().arguments;
  const bool identify = arguments.rfind("identify", 0) == 0;
  const auto r = test::run_fuzzysmc(arguments + (identify ? " --make-sample " : " --out ") + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, StartsWith("fuzzysmc: " + GetParam().message));
  EXPECT_LT(r.err.size(), 300u) << r.err;  // issue 20: a message a user reads in one go
  EXPECT_FALSE(fs::exists(out));
}

const std::string seed_range = "expected a whole number from 0 to 18446744073709551615, got ";

INSTANTIATE_TEST_SUITE_P(
    Flags, FlagRange,
    ::testing::Values(
        BadFlag{"duration_negative", "identify --duration-s -1", "--duration-s: expected a number > 0 and <= 1000000, got '-1'"},
        BadFlag{"duration_zero", "identify --duration-s 0", "--duration-s: expected a number > 0 and <= 1000000, got '0'"},
        BadFlag{"duration_nan", "identify --duration-s nan", "--duration-s: expected a number > 0 and <= 1000000, got 'nan'"},
        BadFlag{"noise_negative", "identify --noise-percent -1", "--noise-percent: expected a number from 0 to 100, got '-1'"},
        BadFlag{"noise_nan", "identify --noise-percent nan", "--noise-percent: expected a number from 0 to 100, got 'nan'"},
        BadFlag{"noise_huge", "identify --noise-percent 1e308", "--noise-percent: expected a number from 0 to 100, got '1e308'"},
        BadFlag{"noise_rad_inf", "identify --noise-rad inf", "--noise-rad: expected a number from 0 to 1000000, got 'inf'"},
        BadFlag{"rate_zero", "identify --sample-rate-hz 0", "--sample-rate-hz: expected a number > 0 and <= 10000000"},
        BadFlag{"identify_seed_negative", "identify --seed -1", "--seed: " + seed_range + "'-1'"},
        BadFlag{"identify_noise_seed_huge", "identify --noise-seed 99999999999999999999",
                "--noise-seed: " + seed_range + "'99999999999999999999'"},
        BadFlag{"tune_seed_negative", "tune --seed -1", "--seed: " + seed_range + "'-1'"},
        BadFlag{"benchmark_seed_huge", "benchmark --quick --seed 99999999999999999999",
                "--seed: " + seed_range + "'99999999999999999999'"},
        BadFlag{"threads_negative", "tune --threads -1", "--threads: expected a whole number from 0 to 2147483647, got '-1'"},
        BadFlag{"max_evals_fraction", "tune --max-evals 2.5", "--max-evals: expected a whole number from 1 to 2147483647"},
        BadFlag{"max_time_nan", "tune --max-time nan", "--max-time: expected a number that is > 0 (or infinite for no limit), got 'nan'"},
        BadFlag{"max_delay_negative", "identify --max-delay -2", "--max-delay: expected a whole number from 0 to 1000"},
        // Issue 20: the flag said 100000 while the fit refused more than 1000 as options.max_delay_samples.
        BadFlag{"max_delay_above_the_fit_s_limit", "identify --data scenarios/servo-step.csv --delay --max-delay 5000",
                "--max-delay: expected a whole number from 0 to 1000, got '5000'"}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(FlagRange, ALargestSeedIsASeed) {
  const test::ScratchFolder scratch("flag-seed-max");
  const auto r = test::run_fuzzysmc("identify --make-sample " + (scratch / "s.csv").string() +
                                    " --input prbs --seed 18446744073709551615 --duration-s 0.1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace fsmc
