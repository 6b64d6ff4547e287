#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "fsmc/study/summary.hpp"
#include "fsmc/study/verdict.hpp"

namespace fsmc::study {
namespace {

using ::testing::HasSubstr;

//! A run whose every leg has max |e| = max_error and the given chattering, on a motion whose
//! references sweep 0.2 rad.
ControllerRun run_with(const std::string& controller, double max_error, double chattering) {
  ControllerRun run{.controller = controller};
  for (LegMetrics& leg : run.metrics.legs) {
    leg.error.max_abs_error = max_error;
    leg.chattering = chattering;
  }
  for (LegTrace& leg : run.trace.legs) leg.reference = {0.1, 0.3, 0.25};
  return run;
}

//! Classic and fuzzy on the cases the claims read; `fuzzy_error[case]` and the same for classic.
StudyResult study_with(const std::vector<double>& classic_error, const std::vector<double>& fuzzy_error) {
  StudyResult r;
  r.model = r.scenario.plant;
  for (const char* name : {"nominal", "model_+20", "model_-20", "model_+40", "model_-40", "disturbance_x2", "position_only"})
    r.cases.push_back({.name = name});
  ControllerStudy classic{.kind = ControllerKind::classic};
  ControllerStudy fuzzy{.kind = ControllerKind::fuzzy};
  for (std::size_t k = 0; k < r.cases.size(); ++k) {
    classic.runs.push_back(run_with("classic", classic_error[k], 1000.0));
    fuzzy.runs.push_back(run_with("fuzzy", fuzzy_error[k], k == 0 ? 50.0 : 300.0));
  }
  r.controllers = {classic, fuzzy};
  return r;
}

TEST(CheckClaims, EachClaimIsTheRatioItsMeasureNamesAgainstItsThreshold) {
  //                       nominal  +20    -20    +40    -40    d x2   position
  const StudyResult r = study_with({1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4},
                                   {1e-3, 1.2e-3, 1.6e-3, 9e-3, 2e-3, 2.5e-3, 1e-3});
  const std::vector<ClaimCheck> claims = check_claims(r);
  ASSERT_EQ(claims.size(), 4u);
  // smooth: fuzzy chattering / classic chattering on the nominal case
  EXPECT_DOUBLE_EQ(claims[0].fuzzy_ratio, 50.0 / 1000.0);
  EXPECT_TRUE(claims[0].supported);
  EXPECT_THAT(claims[0].finding, HasSubstr("300 V/s"));  // the position-only chattering is reported
  // superposed: max |e| / the joint excursion (0.3 - 0.1 = 0.2 rad)
  EXPECT_DOUBLE_EQ(claims[1].fuzzy_ratio, 1e-3 / 0.2);
  EXPECT_TRUE(claims[1].supported);
  // rejection: doubled / nominal
  EXPECT_DOUBLE_EQ(claims[2].fuzzy_ratio, 2.5);
  EXPECT_FALSE(claims[2].supported);
  EXPECT_THAT(claims[2].finding, HasSubstr("Below the threshold: classic."));
  // The fuzzy term's reach (hand-picked: output_scale 0.4 V times the centroid at the edge) against D / b0.
  EXPECT_THAT(claims[2].finding, HasSubstr("against the D / b0 = 0.665 V"));
  // insensitive: the worse of +-20 % over nominal; +-40 % only in the finding
  EXPECT_DOUBLE_EQ(claims[3].fuzzy_ratio, 1.6);
  EXPECT_FALSE(claims[3].supported);
  EXPECT_THAT(claims[3].finding, HasSubstr("At +-40 % the ratio is 9 for fuzzy SMC"));
  for (const ClaimCheck& claim : claims) {
    ASSERT_EQ(claim.ratios.size(), 2u);
    EXPECT_EQ(claim.ratios[1].first, "fuzzy");
    EXPECT_EQ(claim.ratios[1].second, claim.fuzzy_ratio);
    EXPECT_THAT(claim.finding, HasSubstr(claim.supported ? "is supported" : "is not supported"));
  }
  EXPECT_DOUBLE_EQ(claims[0].ratios[0].second, 1.0);  // classic against itself
}

TEST(CheckClaims, ARunThatDivergedFailsItsClaimAndAReferenceThatDivergedLeavesItUnjudged) {
  StudyResult r = study_with({1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4}, {1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3});
  r.controllers[1].runs[1].failure = RunFailure{.time_s = 2.0, .leg = 1, .message = "lost"};  // fuzzy, model_+20
  r.controllers[0].runs[0].failure = RunFailure{.time_s = 1.0, .leg = 0, .message = "lost"};  // classic, nominal
  const std::vector<ClaimCheck> claims = check_claims(r);
  ASSERT_EQ(claims.size(), 4u);
  EXPECT_TRUE(std::isnan(claims[0].fuzzy_ratio));  // smooth is measured against classic's nominal run
  EXPECT_FALSE(claims[0].supported);
  EXPECT_THAT(claims[0].finding, HasSubstr("cannot be judged"));
  EXPECT_TRUE(std::isinf(claims[3].fuzzy_ratio));  // insensitive: the worse of +-20 % diverged
  EXPECT_FALSE(claims[3].supported);
  EXPECT_DOUBLE_EQ(claims[1].fuzzy_ratio, 1e-3 / 0.2);  // the excursion comes from a run that completed
}

TEST(CheckClaims, NeedsClassicAndFuzzyToJudgeAnything) {
  StudyResult r = study_with({1, 1, 1, 1, 1, 1, 1}, {1, 1, 1, 1, 1, 1, 1});
  r.controllers.pop_back();
  EXPECT_TRUE(check_claims(r).empty());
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
                        s.energy, s.peak_u, s.saturated_fraction})
    EXPECT_NE(member, 0.0);
  EXPECT_EQ(s.joint_iae + s.joint_rms + s.joint_max + s.task_iae + s.task_rms + s.task_max + s.chattering + s.energy +
                s.peak_u + s.saturated_fraction,
            bit - 1.0);
}

TEST(Summarise, CombinesTheLegsAsTheTablesSay) {
  Metrics m;
  for (int i = 0; i < 3; ++i) {
    LegMetrics& leg = m.legs[static_cast<std::size_t>(i)];
    leg.error = {.iae = 1.0 + i, .rms = 3.0 * (i == 0), .max_abs_error = 0.1 * (i + 1)};
    leg.chattering = 10.0 * (i + 1);
    leg.peak_u = 1.0 + (i == 1);
  }
  m.task_mm.max_abs_error = 7.0;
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
