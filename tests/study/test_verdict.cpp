#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "fsmc/study/summary.hpp"
#include "fsmc/study/verdict.hpp"

namespace fsmc::study {
namespace {

using ::testing::HasSubstr;

//! The largest joint excursion of the paper's motion, from the end points' inverse kinematics
//! (each joint moves monotonically along the straight path).
double paper_excursion() {
  const Scenario s = Scenario::paper();
  const ParallelRobot robot(s.geometry());
  return (robot.inverse(s.task_motion().end_m) - robot.inverse(s.task_motion().start_m)).cwiseAbs().maxCoeff();
}

//! A run whose every leg has max |e| = max_error and the given chattering.
ControllerRun run_with(const std::string& controller, double max_error, double chattering) {
  ControllerRun run{.controller = controller};
  run.metrics.legs.resize(3);
  run.trace.legs.resize(3);
  for (LegMetrics& leg : run.metrics.legs) {
    leg.error.max_abs_error = max_error;
    leg.chattering = chattering;
  }
  for (LegTrace& leg : run.trace.legs) leg.reference = {0.1, 0.3, 0.25};
  return run;
}

//! The judging cases the claims read, in this order.
const std::vector<JudgingCase> read_cases = {
    JudgingCase::nominal,        JudgingCase::inertia_half,  JudgingCase::inertia_double, JudgingCase::friction_x3,
    JudgingCase::amplifier_up,   JudgingCase::amplifier_down, JudgingCase::disturbance_x2, JudgingCase::position_only,
    JudgingCase::model_up,       JudgingCase::model_down};

//! Classic, fuzzy and fuzzy_paper on every judging case; on the cases the claims read,
//! `fuzzy_error[i]` is the max |e| on read_cases[i] and the same for classic (fuzzy_paper runs as
//! fuzzy does); the other cases run as nominal.
StudyResult study_with(const std::vector<double>& classic_error, const std::vector<double>& fuzzy_error) {
  StudyResult r;
  r.model = r.scenario.plant;
  ControllerStudy classic{.kind = ControllerKind::classic, .name = "classic"};
  ControllerStudy fuzzy{.kind = ControllerKind::fuzzy, .name = "fuzzy"};
  for (JudgingCase c : all_judging_cases) {
    r.cases.push_back({.name = std::string(to_string(c)), .judging = c});
    const auto read = std::find(read_cases.begin(), read_cases.end(), c);
    const std::size_t k = read == read_cases.end() ? 0 : static_cast<std::size_t>(read - read_cases.begin());
    classic.runs.push_back(run_with("classic", classic_error[k], 1000.0));
    fuzzy.runs.push_back(run_with("fuzzy", fuzzy_error[k], k == 0 ? 50.0 : 300.0));
  }
  ControllerStudy paper = fuzzy;
  paper.name = "fuzzy_paper";
  r.controllers = {classic, fuzzy, paper};
  return r;
}

TEST(CheckClaims, EachClaimIsTheRatioItsMeasureNamesAgainstItsThreshold) {
  //       nominal  J/2   J x2  fric  Ka+   Ka-   d x2  pos   model+ model-
  const StudyResult r = study_with({1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4},
                                   {1e-3, 1.2e-3, 1.6e-3, 1e-3, 1e-3, 1.1e-3, 2.5e-3, 1e-3, 9e-3, 2e-3});
  const std::vector<ClaimCheck> claims = check_claims(r);
  ASSERT_EQ(claims.size(), 4u);
  // smooth: fuzzy chattering / classic chattering on the nominal case
  EXPECT_DOUBLE_EQ(claims[0].fuzzy_ratio, 50.0 / 1000.0);
  EXPECT_TRUE(claims[0].supported);
  EXPECT_THAT(claims[0].finding, HasSubstr("300 V/s"));  // the position-only chattering is reported
  // superposed: max |e| / the joint excursion of the motion
  EXPECT_NEAR(claims[1].fuzzy_ratio, 1e-3 / paper_excursion(), 1e-12);
  EXPECT_TRUE(claims[1].supported);
  // rejection: doubled / nominal
  EXPECT_DOUBLE_EQ(claims[2].fuzzy_ratio, 2.5);
  EXPECT_FALSE(claims[2].supported);
  EXPECT_THAT(claims[2].finding, HasSubstr("Below the threshold: classic."));
  // The fuzzy term's reach (hand-picked: output_scale 0.4 V times the centroid at the edge) against D / b0.
  EXPECT_THAT(claims[2].finding, HasSubstr("against the D / b0 = 0.665 V"));
  EXPECT_THAT(claims[2].finding, HasSubstr("fuzzy_paper"));
  // insensitive: the worst of the plant cases over nominal, never the model cases (9e-3 there)
  EXPECT_DOUBLE_EQ(claims[3].fuzzy_ratio, 1.6);
  EXPECT_FALSE(claims[3].supported);
  EXPECT_THAT(claims[3].finding, HasSubstr("the ratio is 9 for fuzzy SMC"));
  for (const ClaimCheck& claim : claims) {
    ASSERT_EQ(claim.ratios.size(), 3u);
    EXPECT_EQ(claim.ratios[1].first, "fuzzy");
    EXPECT_EQ(claim.ratios[1].second, claim.fuzzy_ratio);
    EXPECT_EQ(claim.ratios[2].first, "fuzzy_paper");
    EXPECT_THAT(claim.finding, HasSubstr(claim.supported ? "is supported" : "is not supported"));
  }
  EXPECT_DOUBLE_EQ(claims[0].ratios[0].second, 1.0);  // classic against itself
}

TEST(CheckClaims, ARunThatDivergedFailsItsClaimAndAReferenceThatDivergedLeavesItUnjudged) {
  StudyResult r = study_with(std::vector<double>(10, 1e-4), std::vector<double>(10, 1e-3));
  const RunFailure lost{.time_s = 2.0, .leg = 1, .message = "lost"};
  r.controllers[1].runs[index_of(JudgingCase::inertia_double)].failure = lost;  // fuzzy
  r.controllers[0].runs[index_of(JudgingCase::nominal)].failure = lost;         // classic
  const std::vector<ClaimCheck> claims = check_claims(r);
  ASSERT_EQ(claims.size(), 4u);
  EXPECT_TRUE(std::isnan(claims[0].fuzzy_ratio));  // smooth is measured against classic's nominal run
  EXPECT_FALSE(claims[0].supported);
  EXPECT_THAT(claims[0].finding, HasSubstr("cannot be judged"));
  EXPECT_TRUE(std::isinf(claims[3].fuzzy_ratio));  // insensitive: a plant case diverged
  EXPECT_FALSE(claims[3].supported);
  EXPECT_NEAR(claims[1].fuzzy_ratio, 1e-3 / paper_excursion(), 1e-12);  // the excursion is the motion's
}

TEST(CheckClaims, AMissingCaseOrControllerFailsLoudlyInsteadOfFallingBackToNominal) {
  // A case left out moves every later one off its index: the first case out of place is named.
  for (JudgingCase missing : all_judging_cases) {
    StudyResult r = study_with(std::vector<double>(10, 1e-4), std::vector<double>(10, 1e-3));
    const auto index = static_cast<std::ptrdiff_t>(index_of(missing));
    r.cases.erase(r.cases.begin() + index);
    for (ControllerStudy& c : r.controllers) c.runs.erase(c.runs.begin() + index);
    const std::string name(to_string(missing));
    EXPECT_THAT([&] { (void)check_claims(r); }, ::testing::ThrowsMessage<std::logic_error>(HasSubstr("'" + name + "'")))
        << name;
  }
  {
    // Two cases swapped: each is found by what it is, never by where a name happens to be.
    StudyResult r = study_with(std::vector<double>(10, 1e-4), std::vector<double>(10, 1e-3));
    std::swap(r.cases[index_of(JudgingCase::delay_1)], r.cases[index_of(JudgingCase::position_only)]);
    EXPECT_THAT([&] { (void)check_claims(r); }, ::testing::ThrowsMessage<std::logic_error>(HasSubstr("'delay_1'")));
  }
  StudyResult r = study_with(std::vector<double>(10, 1e-4), std::vector<double>(10, 1e-3));
  r.controllers.pop_back();
  EXPECT_THAT([&] { (void)check_claims(r); }, ::testing::ThrowsMessage<std::logic_error>(HasSubstr("'fuzzy_paper'")));
}

TEST(SummaryFields, ListEveryMemberOfTheSummaryOnceWithAUnitInItsKey) {
  static_assert(sizeof(RunSummary) % sizeof(double) == 0);
  ASSERT_EQ(summary_fields().size(), sizeof(RunSummary) / sizeof(double));
  // Field i adds 2^i to its member: a member listed twice gets two bits and leaves another at 0.
  RunSummary s;
  std::set<std::string_view> keys;
  double bit = 1.0;
  for (const SummaryField& field : summary_fields()) {
    keys.insert(field.key);
    EXPECT_FALSE(field.heading.empty());
    s.*field.value += bit;
    bit *= 2.0;
  }
  EXPECT_EQ(keys.size(), summary_fields().size());
  for (double member : {s.joint_iae, s.joint_rms, s.joint_max, s.task_iae, s.task_rms, s.task_max, s.chattering,
                        s.energy, s.peak_u, s.saturated_fraction, s.leg_mismatch, s.internal_torque, s.internal_joule})
    EXPECT_NE(member, 0.0);
  EXPECT_EQ(s.joint_iae + s.joint_rms + s.joint_max + s.task_iae + s.task_rms + s.task_max + s.chattering + s.energy +
                s.peak_u + s.saturated_fraction + s.leg_mismatch + s.internal_torque + s.internal_joule,
            bit - 1.0);
}

TEST(Summarise, CombinesTheLegsAsTheTablesSay) {
  Metrics m;
  m.legs.resize(3);
  for (int i = 0; i < 3; ++i) {
    LegMetrics& leg = m.legs[static_cast<std::size_t>(i)];
    leg.error = {.iae = 1.0 + i, .rms = 3.0 * (i == 0), .max_abs_error = 0.1 * (i + 1)};
    leg.chattering = 10.0 * (i + 1);
    leg.peak_u = 1.0 + (i == 1);
  }
  m.task_mm = ErrorMetrics{.max_abs_error = 7.0};
  const RunSummary s = summarise(m);
  EXPECT_DOUBLE_EQ(s.joint_iae, 2.0);  // mean
  EXPECT_DOUBLE_EQ(s.joint_rms, 3.0 / std::sqrt(3.0));  // root of the mean square
  EXPECT_DOUBLE_EQ(s.joint_max, 0.3);  // worst leg
  EXPECT_DOUBLE_EQ(s.chattering, 20.0);
  EXPECT_DOUBLE_EQ(s.peak_u, 2.0);
  EXPECT_DOUBLE_EQ(s.task_max, 7.0);
}

}  // namespace
}  // namespace fsmc::study
