// IdentificationOptions' table (identification_option_fields): every member that holds a value
// is a row, checked by its rule and named as the caller wrote it (the member, or identify's flag).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <string>

#include "fsmc/identification/identify.hpp"
#include "fsmc/identification/motor_identification.hpp"
#include "fsmc/identification/structure_selection.hpp"
#include "support/input_error.hpp"
#include "support/option_table_checks.hpp"

namespace fsmc::identification {
namespace {

using ::testing::HasSubstr;
using test::input_error_of;

TEST(IdentificationOptions, TheDefaultsKeepEveryRuleAndEveryNameIsOneOfAKind) {
  EXPECT_NO_THROW(validate(IdentificationOptions{}));
  std::set<std::string_view> names, flags;
  for (const auto& f : identification_option_fields) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    if (!f.flag.empty()) {
      EXPECT_TRUE(flags.insert(f.flag).second) << f.flag;
    }
  }
}

TEST(IdentificationOptions, AValueOutsideItsRuleIsNamedByMemberOrFlag) {
  IdentificationOptions o;
  o.max_iterations = 0;
  EXPECT_EQ(input_error_of([&] { validate(o); }), "options.max_iterations must be >= 1, got 0");
  EXPECT_EQ(input_error_of([&] { validate(o, "options", FieldNames::flag); }), "--max-iterations must be >= 1, got 0");
  IdentificationOptions lags;
  lags.residual_lags = 0;
  EXPECT_EQ(input_error_of([&] { validate(lags); }), "options.residual_lags must be >= 1, got 0");
  IdentificationOptions scale;
  scale.loss_scale_rad = -1e-3;
  EXPECT_THAT(input_error_of([&] { validate(scale, "fit"); }), HasSubstr("fit.loss_scale_rad must be finite and > 0"));
  IdentificationOptions tolerance;
  tolerance.gradient_tolerance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(input_error_of([&] { validate(tolerance); }), HasSubstr("options.gradient_tolerance must be finite and >= 0"));
}

TEST(IdentificationOptions, TheChecksAcrossMembersStayAfterTheTable) {
  IdentificationOptions o;
  o.estimate_delay = true;
  o.max_delay_samples = 1001;
  EXPECT_EQ(input_error_of([&] { validate(o); }), "options.max_delay_samples must be <= 1000, got 1001");
  o.estimate_delay = false;  // without estimate_delay the bound does not apply
  EXPECT_NO_THROW(validate(o));
}

// The selection's and the motor experiment's tables against their validate().
TEST(IdentificationOptions, TheSelectionAndTheMotorExperimentCheckEachFieldByItsRule) {
  EXPECT_EQ(test::expect_each_field_refused_by_name(
                structure_selection_option_fields, [](const StructureSelectionOptions& o) { validate(o); }, "selection"),
            1);
  EXPECT_EQ(test::expect_each_field_refused_by_name(
                motor_experiment_option_fields, [](const MotorExperimentOptions& o) { validate(o); }, "motor_experiment"),
            1);
  MotorExperimentOptions short_step;
  short_step.step.duration_s = 0.01;  // 10 samples: the plan's own check, under the plan's name
  EXPECT_THAT(input_error_of([&] { validate(short_step); }), HasSubstr("motor_experiment.step.duration_s"));
  StructureSelectionOptions never_tied;
  never_tied.tie_percent = std::nan("");
  EXPECT_THAT(input_error_of([&] { (void)select_structure(SampledRecord{}, IdentificationOptions{}, {}, {}, never_tied); }),
              HasSubstr("selection.tie_percent"));
}

}  // namespace
}  // namespace fsmc::identification
