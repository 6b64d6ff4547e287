// Our FLL and FIS files in fuzzylite itself (libfuzzylite-dev, when installed): the exported
// diagonal controller must give fuzzylite the same map fuzzysmc computes. fuzzylite samples the
// centroid at the file's resolution, so it is held against two references of ours:
//   - evaluate_sampled() at that same resolution (the same midpoint rule, an independent
//     implementation of it): agreement to rounding shows the file means to fuzzylite exactly what
//     the rule base means to us;
//   - the exact centroid: they differ by the sampling error, which falls as 1/resolution^2 (the
//     aggregated set is continuous and piecewise linear), checked by a bound and by its rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "fsmc/core/fuzzy_rule_base.hpp"
#include "fsmc/core/rule_base_smc.hpp"
#include "fsmc/io/fuzzy_interchange.hpp"

#ifdef FSMC_HAVE_FUZZYLITE
#include <fl/Headers.h>
#endif

namespace fsmc::io {
namespace {

const FuzzySmcGains tuned{.surface = {.c0 = 12345.678, .c1 = 201.5}, .k = 0.05, .input_scale = 0.37,
                          .output_scale = 0.52, .spread_alpha = 1.3};

#ifdef FSMC_HAVE_FUZZYLITE

// fuzzylite compares with a tolerance (1e-6 by default), e.g. a membership within it of a peak
// counts as 1; a tiny one keeps its own rounding out of the comparison.
class FuzzyliteFixture : public ::testing::Test {
protected:
  void SetUp() override {
    saved_ = fl::fuzzylite::macheps();
    fl::fuzzylite::setMachEps(1e-14);
  }
  void TearDown() override { fl::fuzzylite::setMachEps(saved_); }

  //! fuzzylite's output for S, with the engine's only input and output.
  static double fuzzylite_output(fl::Engine& engine, double s) {
    engine.getInputVariable(0)->setValue(s);
    engine.process();
    return engine.getOutputVariable(0)->getValue();
  }

private:
  fl::scalar saved_ = 0.0;
};

struct Agreement {
  double vs_sampled = 0.0;  //!< max |fuzzylite - evaluate_sampled| over the sweep
  double vs_exact = 0.0;    //!< max |fuzzylite - evaluate|
};

Agreement sweep(fl::Engine& engine, const fuzzy::MamdaniRuleBase& rb, int resolution) {
  Agreement a;
  const double half = rb.input().universe.max;
  constexpr int points = 2001;
  for (int i = 0; i < points; ++i) {
    const double s = -half + 2.0 * half * i / (points - 1);
    engine.getInputVariable(0)->setValue(s);
    engine.process();
    const double theirs = engine.getOutputVariable(0)->getValue();
    a.vs_sampled = std::max(a.vs_sampled, std::abs(theirs - rb.evaluate_sampled(s, resolution)));
    a.vs_exact = std::max(a.vs_exact, std::abs(theirs - rb.evaluate(s)));
  }
  return a;
}

TEST_F(FuzzyliteFixture, OurFllGivesFuzzyliteOurMap) {
  const fuzzy::MamdaniRuleBase rb = scaled_diagonal_rule_base(tuned);
  const double range = rb.output().universe.max - rb.output().universe.min;
  Agreement previous;
  for (const int resolution : {250, 500, 1000}) {
    const std::string fll = rule_base_to_fll(rb, {.name = "diagonal", .resolution = resolution});
    const std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(fll));
    ASSERT_TRUE(engine->isReady()) << fll;
    const Agreement a = sweep(*engine, rb, resolution);
    EXPECT_LE(a.vs_sampled, 1e-13 * range) << "resolution " << resolution;
    // The midpoint rule is exact on each linear piece of the aggregated set (continuous, piecewise
    // linear) for the area, and errs by O(dx^2) at its kinks and on the moment's quadratic pieces,
    // dx = range / resolution: so the error must fall as 1/resolution^2 (4x per doubling, checked
    // as > 3x). Its constant, about 0.7 dx^2 for this rule base, is measured, not derived: the
    // bound dx^2 gives it room, not a proof.
    const double dx = range / resolution;
    EXPECT_LE(a.vs_exact, dx * dx) << "resolution " << resolution;
    if (previous.vs_exact > 0.0) {
      EXPECT_LT(a.vs_exact, previous.vs_exact / 3.0) << "not O(1/resolution^2)";
    }
    previous = a;
    std::printf("FLL, resolution %d: max |fuzzylite - sampled| = %.3g, max |fuzzylite - exact| = %.3g (range %.3g)\n",
                resolution, a.vs_sampled, a.vs_exact, range);
  }
}

TEST_F(FuzzyliteFixture, OurFisGivesFuzzyliteOurMap) {
  const fuzzy::MamdaniRuleBase rb = scaled_diagonal_rule_base(tuned);
  const std::string fis = rule_base_to_fis(rb, {.name = "diagonal"});
  const std::unique_ptr<fl::Engine> engine(fl::FisImporter().fromString(fis));
  ASSERT_TRUE(engine->isReady()) << fis;
  // A FIS file names no resolution: fuzzylite's importer takes its default, which it reports.
  const auto* centroid = dynamic_cast<const fl::IntegralDefuzzifier*>(engine->getOutputVariable(0)->getDefuzzifier());
  ASSERT_NE(centroid, nullptr);
  const int resolution = centroid->getResolution();
  const Agreement a = sweep(*engine, rb, resolution);
  const double range = rb.output().universe.max - rb.output().universe.min;
  EXPECT_LE(a.vs_sampled, 1e-13 * range);
  const double dx = range / resolution;
  EXPECT_LE(a.vs_exact, dx * dx);
  std::printf("FIS, resolution %d: max |fuzzylite - sampled| = %.3g, max |fuzzylite - exact| = %.3g (range %.3g)\n",
              resolution, a.vs_sampled, a.vs_exact, range);
}

// A user's rule base, not ours: uneven terms of every supported kind (a Ramp, a trapezoid with an
// infinite foot, a triangle with a vertical edge), read by our reader and by fuzzylite's; over a
// sweep that leaves the range on both sides (both clamp: lock-range), fuzzylite's sampled
// centroid must be our sampled one.
TEST_F(FuzzyliteFixture, AUsersFllMeansToUsWhatItMeansToFuzzylite) {
  const std::string fll =
      "Engine: user\nInputVariable: s\n  enabled: true\n  range: -2.000 3.000\n  lock-range: true\n"
      "  term: neg Ramp 0.250 -1.500\n  term: zero Triangle -1.000 -1.000 1.200\n"
      "  term: pos Trapezoid 0.500 1.000 2.500 inf\nOutputVariable: u\n  enabled: true\n  range: -4.000 5.000\n"
      "  lock-range: false\n  aggregation: Maximum\n  defuzzifier: Centroid 500\n  default: 0\n"
      "  lock-previous: false\n  term: up Triangle 0.000 2.000 5.000\n  term: none Trapezoid -1.000 -0.500 0.000 1.500\n"
      "  term: down Ramp -1.000 -4.000\nRuleBlock: \n  enabled: true\n  implication: Minimum\n"
      "  activation: General\n  rule: if s is neg then u is up\n  rule: if s is zero then u is none\n"
      "  rule: if s is pos then u is down\n";
  const fuzzy::MamdaniRuleBase rb = parse_fll(fll, "user.fll");
  const std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(fll));
  ASSERT_TRUE(engine->isReady());
  double worst = 0.0;
  for (int i = 0; i <= 3000; ++i) {
    const double s = -3.0 + 7.0 * i / 3000;
    worst = std::max(worst, std::abs(fuzzylite_output(*engine, s) - rb.evaluate_sampled(s, 500)));
  }
  EXPECT_LE(worst, 1e-13 * 9.0);
  std::printf("a user's FLL: max |fuzzylite - our sampled centroid| = %.3g over S in [-3, 4]\n", worst);
}

#else

TEST(FuzzyliteAgreement, OurFllGivesFuzzyliteOurMap) {
  GTEST_SKIP() << "fuzzylite not found (pkg-config fuzzylite; Debian: apt-get install libfuzzylite-dev)";
}

TEST(FuzzyliteAgreement, OurFisGivesFuzzyliteOurMap) {
  GTEST_SKIP() << "fuzzylite not found (pkg-config fuzzylite; Debian: apt-get install libfuzzylite-dev)";
}

#endif

}  // namespace
}  // namespace fsmc::io
