// The study's options tables (study_option_fields, robustness_option_fields): each field checked
// by its rule and named as the caller wrote it, the member from C++ (and Python), the flag from
// the command line; a bad option is refused before any work.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fsmc/study/robustness.hpp"
#include "fsmc/study/study.hpp"
#include "support/input_error.hpp"

namespace fsmc::study {
namespace {

using ::testing::HasSubstr;
using test::input_error_of;

TEST(StudyOptions, TheDefaultsKeepEveryRule) {
  EXPECT_NO_THROW(validate(StudyOptions{}));
  EXPECT_NO_THROW(validate(RobustnessOptions{}));
}

TEST(StudyOptions, ANegativeBudgetIsNamedByItsMemberOrItsFlag) {
  StudyOptions options;
  options.tuning_evaluations = -1;
  EXPECT_EQ(input_error_of([&] { validate(options); }), "tuning_evaluations must be >= 0, got -1");
  EXPECT_EQ(input_error_of([&] { validate(options, FieldNames::flag); }), "--tuning-evals must be >= 0, got -1");
  StudyOptions truths;
  truths.monte_carlo_truths = -8;  // no flag sets it: the member's name either way
  EXPECT_THAT(input_error_of([&] { validate(truths, FieldNames::flag); }), HasSubstr("monte_carlo_truths"));
}

TEST(StudyOptions, TheStudyRefusesThemBeforeItStarts) {
  StudyOptions options;
  options.threads = -2;
  bool started = false;
  options.progress = [&](const std::string&) { started = true; };
  EXPECT_THAT(input_error_of([&] { (void)run_study(Scenario::paper(), options); }), HasSubstr("threads must be >= 0"));
  EXPECT_FALSE(started);
}

TEST(RobustnessOptions, ALimitThatIsNoLimitIsRefusedByName) {
  RobustnessOptions options;
  options.voltage_limit_v = 0.0;
  const Scenario s = Scenario::paper();
  EXPECT_THAT(input_error_of([&] { (void)robustness_cases(s, s.plant, options); }),
              HasSubstr("voltage_limit_v must be finite and > 0, got 0"));
}

}  // namespace
}  // namespace fsmc::study
