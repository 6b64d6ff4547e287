// Uncertainty that means something, and an estimator that wastes no information: 50 fits of the
// issue's PRBS case (5 ms clock, 2 s at 1 kHz, 0.1 % noise), one per noise seed, against the
// standard errors each fit reports and against the Cramer-Rao bound of design_experiment.
//
// With 50 fits, a 95 % interval covers the truth in >= 43 of them with probability ~0.9, and the
// sample spread is within 20 % of the bound with probability ~0.95 when the estimator is
// efficient: the seeds are fixed, so the outcome is too, and these thresholds still bite (a
// standard error too small by 30 %, or an estimator 30 % worse than the bound, fails them).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "fsmc/identification/experiment_design.hpp"
#include "fsmc/identification/identify.hpp"
#include "identification_fixture.hpp"

namespace fsmc::identification {
namespace {

constexpr int seeds = 50;

// One test for the three properties: ctest runs every test in its own process, and the 50 fits
// are the cost (~0.1 s here, seconds under the sanitizers); each property fails on its own line.
TEST(IdentifyStatistics, FiftyNoiseSeedsCoverTheTruthAndSpreadAsTheCramerRaoBound) {
  const ThirdOrderPlant truth = test::paper_plant();
  const ExperimentPlan plan = test::prbs_plan(0.001);
  const ExperimentDesign bound = design_experiment(truth, plan);
  std::vector<IdentificationResult> fits;
  for (int s = 0; s < seeds; ++s) {
    fits.push_back(identify_third_order(simulate_experiment(truth, plan, 5000 + s)));
    EXPECT_TRUE(fits.back().converged()) << "seed " << 5000 + s << ": " << fits.back().message;
  }
  const std::array<double, 4> values = {truth.a0, truth.a1, truth.a2, truth.b0};
  for (std::size_t i = 1; i < 4; ++i) {
    const std::string& name = bound.coefficients[i].name;
    int covered = 0;
    double sum = 0.0, squares = 0.0, reported = 0.0;
    for (const IdentificationResult& r : fits) {
      const CoefficientEstimate& c = r.coefficients[i];
      if (std::abs(c.value - values[i]) <= 2.0 * c.standard_error) ++covered;
      sum += c.value;
      reported += c.standard_error;
    }
    const double mean = sum / seeds;
    for (const IdentificationResult& r : fits) squares += std::pow(r.coefficients[i].value - mean, 2);
    const double spread = std::sqrt(squares / (seeds - 1));
    const double crb = bound.coefficients[i].standard_error;
    // Two reported standard errors cover the truth in at least 85 % of the fits.
    EXPECT_GE(covered, 43) << name << ": covered in " << covered << " of " << seeds;
    // The spread of the estimates is within 20 % of the Cramer-Rao bound: no information wasted.
    EXPECT_NEAR(spread / crb, 1.0, 0.2) << name << ": spread " << spread << ", bound " << crb;
    // Each fit's own standard error is the bound at its estimate with its noise estimate.
    EXPECT_NEAR(reported / seeds / crb, 1.0, 0.05) << name;
  }
}

}  // namespace
}  // namespace fsmc::identification
