// The sampled record: its mean step, how it is built, and every reason it can be unfit to
// identify from, each found at the right sample and column, in the documented order.
#include "fsmc/core/sampled_record.hpp"
#include "fsmc/core/trajectory.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/enum_table_checks.hpp"
#include "support/input_error.hpp"

namespace fsmc {
namespace {

using test::input_error_of;
using ::testing::HasSubstr;

//! n samples at 1 kHz, u a step at sample 5, y a ramp: a record with nothing wrong.
SampledRecord good(std::size_t n = 60) {
  std::vector<double> u(n, 1.0), y(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (k < 5) u[k] = 0.0;
    y[k] = 1e-3 * static_cast<double>(k);
  }
  return make_sampled_record(1e-3, u, y, 2.0);
}

TEST(SampledRecord, OutputKindsAndColumnsAreNamed) {
  test::check_enum_table<OutputKind>();
  test::check_enum_table<RecordColumn>();
  test::check_enum_table<TimeScaling>();  // trajectory.hpp
  EXPECT_EQ(to_string(OutputKind::speed), "speed");
}

TEST(SampledRecord, MakeSpacesTimesExactlyAndTheMeanStepIsH) {
  const SampledRecord d = good(1001);
  EXPECT_EQ(d.size(), 1001u);
  EXPECT_EQ(d.t[0], 2.0);
  EXPECT_EQ(d.t[1000], 2.0 + 1000 * 1e-3);  // t0 + k h, not a running sum
  EXPECT_NEAR(d.sample_time_s(), 1e-3, 1e-15);
  EXPECT_EQ(SampledRecord{}.sample_time_s(), 0.0);
  EXPECT_FALSE(find_issue(d).has_value());
  EXPECT_NO_THROW(validate(d));
}

TEST(SampledRecord, MakeRefusesMismatchedLengthsAndABadStep) {
  EXPECT_THAT(input_error_of([] {
                (void)make_sampled_record(1e-3, {1, 2}, {1});
              }),
              HasSubstr("u has 2 samples but y has 1"));
  EXPECT_THAT(input_error_of([] { (void)make_sampled_record(0.0, {1}, {1}); }), HasSubstr("sample_time_s"));
}

struct Case {
  const char* name;
  void (*spoil)(SampledRecord&);
  std::optional<RecordColumn> column;
  std::size_t index;
  const char* what;
};

class RecordIssues : public ::testing::TestWithParam<Case> {};

TEST_P(RecordIssues, AreFoundAtTheirSampleAndColumn) {
  const Case& c = GetParam();
  SampledRecord d = good();
  c.spoil(d);
  const auto issue = find_issue(d);
  ASSERT_TRUE(issue.has_value());
  EXPECT_EQ(issue->column, c.column);
  EXPECT_EQ(issue->index, c.index);
  EXPECT_THAT(issue->what, HasSubstr(c.what));
  // validate() says the same as one message naming the field and the sample.
  const std::string message = input_error_of([&] { validate(d, "record"); });
  EXPECT_THAT(message, HasSubstr(c.what));
  if (c.column) {
    EXPECT_THAT(message,
                HasSubstr("record." + std::string(to_string(*c.column)) + "[" + std::to_string(c.index) + "]"));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Records, RecordIssues,
    ::testing::Values(
        Case{"short_u", [](SampledRecord& d) { d.u.pop_back(); }, RecordColumn::u, 59, "has 59 samples but t has 60"},
        Case{"short_y", [](SampledRecord& d) { d.y.resize(10); }, RecordColumn::y, 10, "has 10 samples but t has 60"},
        Case{"too_few", [](SampledRecord& d) { d = good(49); }, std::nullopt, 48, "only 49 samples, at least 50"},
        Case{"nan", [](SampledRecord& d) { d.y[17] = std::nan(""); }, RecordColumn::y, 17,
             "expected a finite number, got nan"},
        Case{"inf", [](SampledRecord& d) { d.u[3] = std::numeric_limits<double>::infinity(); }, RecordColumn::u, 3,
             "got inf"},
        Case{"not_increasing", [](SampledRecord& d) { d.t[20] = d.t[19]; }, RecordColumn::t, 20,
             "time must increase strictly"},
        Case{"zero_input", [](SampledRecord& d) { d.u.assign(d.u.size(), 0.0); }, RecordColumn::u, 0,
             "zero on every sample"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(SampledRecord, IrregularSamplingIsAcceptedUnlessTheCallerAsksForATolerance) {
  SampledRecord d = good();
  d.t[30] += 0.02e-3;  // 2 % of h: an event-driven log
  EXPECT_FALSE(find_issue(d).has_value());
  EXPECT_FALSE(d.uniformly_sampled());
  EXPECT_TRUE(good().uniformly_sampled());
  // The tolerance is the caller's to set.
  const auto issue = find_issue(d, {.sampling_tolerance = 0.01});
  ASSERT_TRUE(issue.has_value());
  EXPECT_EQ(issue->index, 30u);
  EXPECT_THAT(issue->what, HasSubstr("irregular sampling"));
  EXPECT_FALSE(find_issue(good(20), {.min_samples = 20}).has_value());
}

TEST(SampledRecord, AConstantNonZeroInputIsAStepFromRest) {
  SampledRecord d = good();
  d.u.assign(d.u.size(), 12.0);
  EXPECT_FALSE(find_issue(d).has_value());
}

// Issue 20: records scaled by 1e-300 or 1e300 fitted to "fit 100 %, residual 0" or to infinite
// errors. The bounds keep every coefficient's square a normal double (the header derives them):
// the edges are accepted and a factor of ten beyond is refused, at the column and sample of the peak.
TEST(SampledRecord, MagnitudesAFitCannotCarryAreFoundAtTheColumnsPeak) {
  const auto scaled = [](RecordColumn column, double factor) {
    SampledRecord d = good();
    std::vector<double>& values = column == RecordColumn::t ? d.t : column == RecordColumn::u ? d.u : d.y;
    for (double& v : values) v *= factor;
    return d;
  };
  const double peak_y = 1e-3 * 59;  // good()'s ramp ends there
  EXPECT_FALSE(find_issue(scaled(RecordColumn::y, 1e-30 / peak_y)).has_value());
  EXPECT_FALSE(find_issue(scaled(RecordColumn::y, 1e30 / peak_y)).has_value());
  EXPECT_FALSE(find_issue(scaled(RecordColumn::u, 1e-30)).has_value());
  EXPECT_FALSE(find_issue(scaled(RecordColumn::u, 1e30)).has_value());
  EXPECT_FALSE(find_issue(scaled(RecordColumn::t, 1e-6)).has_value());  // h = 1e-9 s
  EXPECT_FALSE(find_issue(scaled(RecordColumn::t, 1e9 / 3.0)).has_value());  // t0 = 2 s: h stays below 1e6 s
  for (const auto& [column, factor] : {std::pair{RecordColumn::y, 1e-31 / peak_y}, {RecordColumn::y, 1e31 / peak_y},
                                       {RecordColumn::u, 1e-31}, {RecordColumn::u, 1e31}, {RecordColumn::y, 1e-300}}) {
    const auto issue = find_issue(scaled(column, factor));
    ASSERT_TRUE(issue.has_value()) << to_string(column) << " x " << factor;
    EXPECT_EQ(issue->column, column);
    EXPECT_EQ(issue->index, column == RecordColumn::y ? 59u : 5u) << "the first sample of the peak";
    EXPECT_THAT(issue->what, HasSubstr("the largest magnitude is"));
    EXPECT_THAT(issue->what, HasSubstr("outside [1e-30, 1e+30]"));
  }
  for (const double factor : {1e-7, 1e300}) {
    const auto issue = find_issue(scaled(RecordColumn::t, factor));
    ASSERT_TRUE(issue.has_value()) << factor;
    EXPECT_EQ(issue->column, RecordColumn::t);
    EXPECT_THAT(issue->what, HasSubstr("the mean sample step is"));
  }
  EXPECT_THAT(input_error_of([&] { validate(scaled(RecordColumn::u, 1e300), "record"); }),
              HasSubstr("record.u[5]: the largest magnitude is 1e+300"));
}

TEST(SampledRecord, ColumnsHaveTheirNames) {
  EXPECT_EQ(to_string(RecordColumn::t), "t");
  EXPECT_EQ(to_string(RecordColumn::u), "u");
  EXPECT_EQ(to_string(RecordColumn::y), "y");
}

}  // namespace
}  // namespace fsmc
