// --structure auto and --validate: a record of each structure picks that structure, validation
// fits follow the truth on records the fit never saw (with their own initial state), and the
// table lists every candidate.
#include "fsmc/identification/structure_selection.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "fsmc/identification/experiment_design.hpp"
#include "fsmc/identification/validation.hpp"
#include "identification_fixture.hpp"

namespace fsmc::identification {
namespace {

using ::testing::HasSubstr;

std::vector<double> times(std::size_t n, double h) {
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = static_cast<double>(k) * h;
  return t;
}

SampledRecord record_of(const ServoModel& model, std::size_t n, double h, std::uint64_t seed, double noise,
                        const Eigen::Vector3d& x0 = Eigen::Vector3d::Zero()) {
  std::vector<double> u = make_input({.kind = InputKind::prbs, .clock_period_s = 10 * h, .seed = seed}, n, h);
  for (std::size_t k = 0; k < n; ++k) u[k] *= 1.0 + 0.5 * static_cast<double>((k / 300) % 3);  // three levels
  std::vector<double> y = simulate_servo(model, times(n, h), u, OutputKind::angle, x0);
  std::vector<double> moved = y;  // the noise is a fraction of the motion, not of the starting angle
  for (double& v : moved) v -= x0(0);
  add_noise(y, noise * test::peak(moved), seed + 100);
  return {.t = times(n, h), .u = std::move(u), .y = std::move(y)};
}

TEST(Validation, AFitPredictsAnotherRecordFromItsOwnInitialState) {
  const ServoModel truth = servo_model_of(test::paper_plant());
  const SampledRecord estimation = record_of(truth, 2000, 1e-3, 1, 0.001);
  // A record cut out of a longer run: moving at the first sample.
  const SampledRecord other = record_of(truth, 1500, 1e-3, 2, 0.001, Eigen::Vector3d(0.3, 0.01, -0.5));
  const IdentificationResult fit = identify_third_order(estimation);
  const ValidationResult v = validate_fit(fit, other, "other.csv");
  EXPECT_GT(v.fit_percent, 99.0);
  EXPECT_NEAR(v.initial_state(0), 0.3, 1e-3);
  // (y'(0) moves y by only y'(0) a2/a1 ~ 4e-5 rad here, about the noise: not held to a tolerance.)
  EXPECT_EQ(v.name, "other.csv");
  EXPECT_EQ(v.fitted_output.size(), other.size());
  EXPECT_TRUE(v.residual_tests.independence.passed());
  // A wrong model predicts it worse.
  IdentificationResult wrong = fit;
  wrong.model.b0 *= 0.7;
  EXPECT_LT(validate_fit(wrong, other).fit_percent, v.fit_percent - 5.0);
}

TEST(StructureSelection, EachStructuresRecordPicksThatStructure) {
  struct Case {
    ServoModel truth;
    const char* expected;
  };
  const Case cases[] = {
      {{.order = ModelOrder::first, .a1 = 20.0, .b0 = 40.0}, "first"},
      {servo_model_of(test::paper_plant()), "third"},
      {{.order = ModelOrder::first, .a1 = 20.0, .b0 = 40.0, .dead_zone_v = 0.3}, "first + dead zone"},
  };
  for (const Case& c : cases) {
    const double h = c.truth.order == ModelOrder::first ? 2e-3 : 1e-3;
    const SampledRecord data = record_of(c.truth, 2000, h, 3, 0.002);
    const StructureSelection s = select_structure(data, {});
    EXPECT_EQ(s.candidates.size(), 12u);
    EXPECT_EQ(s.best().name, c.expected) << s.table();
    EXPECT_THAT(s.reason, HasSubstr("lowest BIC"));
  }
}

TEST(StructureSelection, ValidationRecordsDecideAndTheTableListsEveryCandidate) {
  const ServoModel truth{.order = ModelOrder::first, .a1 = 20.0, .b0 = 40.0};
  const SampledRecord data = record_of(truth, 2000, 2e-3, 4, 0.002);
  const std::vector<SampledRecord> validation = {record_of(truth, 1500, 2e-3, 5, 0.002),
                                                 record_of(truth, 1500, 2e-3, 6, 0.002)};
  const std::vector<std::string> names = {"b.csv", "c.csv"};
  const StructureSelection s = select_structure(data, {}, validation, names);
  EXPECT_EQ(s.best().name, "first") << s.table();
  ASSERT_EQ(s.best().validation.size(), 2u);
  EXPECT_EQ(s.best().validation[1].name, "c.csv");
  EXPECT_GT(s.best().mean_validation_fit_percent, 99.0);
  EXPECT_THAT(s.reason, HasSubstr("validation fit"));
  const std::string table = s.table();
  for (const char* name : {"first", "second", "third + delay + dead zone", "valid. %", "chosen (*): first"})
    EXPECT_THAT(table, HasSubstr(name));
}

// Issue 20: with every candidate's validation fit negative, the best of them was "chosen".
TEST(StructureSelection, ValidationRecordsThatNoCandidatePredictsCannotChoose) {
  const ServoModel truth{.order = ModelOrder::first, .a1 = 20.0, .b0 = 40.0};
  const SampledRecord data = record_of(truth, 2000, 2e-3, 4, 0.002);
  SampledRecord mirrored = record_of(truth, 1500, 2e-3, 5, 0.002);
  for (double& y : mirrored.y) y = -y;  // the same plant wired the other way: no model here predicts it
  const std::vector<SampledRecord> validation = {mirrored};
  const std::vector<std::string> names = {"wired-backwards.csv"};
  const StructureSelection s = select_structure(data, {}, validation, names);
  double lowest_bic = INFINITY;
  for (const StructureCandidate& c : s.candidates) {
    EXPECT_LT(c.mean_validation_fit_percent, 0.0) << c.name;
    if (c.result.converged()) lowest_bic = std::min(lowest_bic, c.result.bic);
  }
  EXPECT_EQ(s.best().result.bic, lowest_bic) << "the choice falls back to BIC";
  EXPECT_THAT(s.reason, HasSubstr("every validation fit is negative: no choice by them"));
  bool warned = false;
  for (const std::string& w : s.best().result.warnings) warned = warned || w.find("cannot choose one") != std::string::npos;
  EXPECT_TRUE(warned);
}

// Issue 20: a fast pole fitted from a record sampled too slowly to show it was reported as determined.
TEST(FitWarnings, APoleBeyondTheRecordsNyquistFrequencyIsWarnedOf) {
  // The paper's plant: |poles| = sqrt(a1) = 348 rad/s for its complex pair. At 10 ms the
  // Nyquist frequency is pi / 0.01 = 314 rad/s, below it; at 1 ms, 3142 rad/s, above.
  const auto warned = [](double h) {
    ExperimentPlan plan = test::prbs_plan(0.002);
    plan.sample_time_s = h;
    plan.duration_s = 2000 * h;
    plan.input.clock_period_s = 5 * h;
    const IdentificationResult r = identify_third_order(simulate_experiment(test::paper_plant(), plan, 3));
    for (const std::string& w : r.warnings)
      if (w.find("beyond the record's Nyquist frequency") != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(warned(0.01));
  EXPECT_FALSE(warned(0.001));
}

}  // namespace
}  // namespace fsmc::identification
