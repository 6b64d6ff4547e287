// The closed-loop detector (feedback_test.hpp), on fits: an open-loop PRBS does not trip it, a
// record whose input a controller computed from the noisy output does, and the fit says so.
#include "fsmc/identification/feedback_test.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "fsmc/core/plant.hpp"
#include "fsmc/identification/experiment_design.hpp"
#include "fsmc/identification/identify.hpp"
#include "identification_fixture.hpp"

namespace fsmc::identification {
namespace {

//! The paper's plant under a PD position loop holding a reference that steps by 1 mrad (the loop closed at
//! 1 kHz, the plant discretised exactly by core's zero-order hold), with sensor noise.
SampledRecord closed_loop_record(std::uint64_t seed) {
  constexpr double h = 1e-3, kp = 40.0, kd = 0.4;
  const DiscretePlant plant = DiscretePlant::discretise(test::paper_plant(), h);
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, 1e-4);
  std::uniform_int_distribution<int> level(-2, 2);
  SampledRecord rec;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  double reference = 0.0, previous = 0.0;
  for (std::size_t k = 0; k < 2000; ++k) {
    if (k % 100 == 0) reference = 0.001 * level(random);
    const double measured = x(0) + noise(random);
    const double u = kp * (reference - measured) - kd * (measured - previous) / h;
    previous = measured;
    rec.t.push_back(static_cast<double>(k) * h);
    rec.u.push_back(u);
    rec.y.push_back(measured);
    x = plant.step(x, u, 0.0, 0.0, 0.0);
  }
  return rec;
}

TEST(FeedbackTest, AnOpenLoopPrbsDoesNotTripIt) {
  int tripped = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const IdentificationResult r =
        identify_third_order(simulate_experiment(test::paper_plant(), test::prbs_plan(0.01), seed));
    EXPECT_TRUE(r.feedback.applicable);
    tripped += r.feedback.feedback();
    EXPECT_THAT(r.warnings, ::testing::Not(::testing::Contains(::testing::HasSubstr("closed loop"))));
  }
  EXPECT_LE(tripped, 1) << "a 99 % test trips on about 1 in 100 open-loop records";
}

// A model that misses dynamics correlates its residuals with past inputs, and through the
// input's own colour a little with later ones: that is no feedback, and is not called one.
TEST(FeedbackTest, AnOpenLoopMisfitIsNotTakenForFeedback) {
  IdentificationOptions first;
  first.order = ModelOrder::first;
  const IdentificationResult r =
      identify(simulate_experiment(test::paper_plant(), test::prbs_plan(0.002), 3), first);
  ASSERT_FALSE(r.residual_tests.independence.passed()) << "the misfit shows";
  EXPECT_THAT(r.warnings, ::testing::Not(::testing::Contains(::testing::HasSubstr("closed loop"))))
      << "forward Q " << r.residual_tests.independence.statistic << ", later inputs' Q " << r.feedback.statistic;
}

TEST(FeedbackTest, AnInputComputedFromTheNoisyOutputTripsItAndTheFitSaysSo) {
  const IdentificationResult r = identify_third_order(closed_loop_record(7));
  ASSERT_TRUE(r.feedback.applicable);
  EXPECT_TRUE(r.feedback.feedback()) << "Q = " << r.feedback.statistic << " <= " << r.feedback.threshold;
  EXPECT_GT(r.feedback.statistic, 3.0 * r.feedback.threshold);
  EXPECT_THAT(r.warnings, ::testing::Contains(::testing::HasSubstr("taken in closed loop")));
}

TEST(FeedbackTest, AConstantInputOrARecordTooShortIsNotTested) {
  const std::vector<double> e = {1, -1, 2, 0, 1, -2, 0, 1, 1, -1, 0, 2}, u(12, 1.0);
  EXPECT_FALSE(test_feedback(e, u).applicable);
  EXPECT_FALSE(test_feedback(std::vector<double>(5, 1.0), std::vector<double>{1, 2, 3, 4, 5}).applicable);
}

}  // namespace
}  // namespace fsmc::identification
