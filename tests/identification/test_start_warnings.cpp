// A record that does not start at rest (identify.cpp, moving_start_warning): fitted from rest it is
// warned of with the start the fit finds when it estimates it; a record from rest is not.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fsmc/identification/experiment_design.hpp"
#include "fsmc/identification/identify.hpp"
#include "identification_fixture.hpp"

namespace fsmc::identification {
namespace {

// Issue 20: a step that did not start at rest fitted b0 = 653 assuming rest and 324 estimating
// the start, with no warning on the first.
TEST(StartWarnings, ARecordThatStartsMovingIsWarnedOfWhenFittedFromRest) {
  const ServoModel model = servo_model_of(test::paper_plant());
  SampledRecord moving = simulate_experiment(test::paper_plant(), test::prbs_plan(0.002), 4);
  // The same record from a start at 0.5 rad/s: the noisy record plus the difference of the starts.
  const std::vector<double> from_speed = simulate_servo(model, moving.t, moving.u, OutputKind::angle, {0.0, 0.5, 0.0});
  const std::vector<double> from_rest_y = simulate_servo(model, moving.t, moving.u);
  for (std::size_t k = 0; k < moving.size(); ++k) moving.y[k] += from_speed[k] - from_rest_y[k];
  const IdentificationResult from_rest = identify_third_order(moving);
  EXPECT_THAT(from_rest.warnings, ::testing::Contains(::testing::AllOf(
                                      ::testing::HasSubstr("The record does not start at rest"),
                                      ::testing::HasSubstr("y' = 0.5"))));
  IdentificationOptions estimated;
  estimated.estimate_initial_state = true;
  const IdentificationResult with_start = identify_third_order(moving, estimated);
  EXPECT_THAT(with_start.warnings, ::testing::Not(::testing::Contains(::testing::HasSubstr("does not start at rest"))));
  const IdentificationResult at_rest = identify_third_order(simulate_experiment(test::paper_plant(), test::prbs_plan(0.002), 4));
  EXPECT_THAT(at_rest.warnings, ::testing::Not(::testing::Contains(::testing::HasSubstr("does not start at rest"))));
}

}  // namespace
}  // namespace fsmc::identification
