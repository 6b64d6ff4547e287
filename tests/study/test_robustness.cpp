#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fsmc/core/errors.hpp"
#include "fsmc/study/robustness.hpp"

namespace fsmc::study {
namespace {

TEST(RobustnessCases, EachCaseChangesOnlyWhatItsNameSays) {
  const Scenario paper = Scenario::paper();
  const ThirdOrderPlant model = paper.plant;
  const auto cases = robustness_cases(paper, model);
  std::vector<std::string> names;
  for (const auto& c : cases) names.push_back(c.name);
  EXPECT_THAT(names, ::testing::ElementsAre("nominal", "model_+20", "model_-20", "model_+40", "model_-40",
                                            "disturbance_x2", "actuator_limit", "period_2ms", "position_only"));
  for (const auto& c : cases) {
    EXPECT_DOUBLE_EQ(c.scenario.plant.b0, paper.plant.b0) << c.name << ": the simulated plant never changes";
    ASSERT_TRUE(c.scenario.controller_model.has_value());
    EXPECT_NO_THROW(validate(c.scenario)) << c.name;
  }
  EXPECT_DOUBLE_EQ(cases[1].scenario.model().b0, 0.8 * model.b0);
  EXPECT_DOUBLE_EQ(cases[4].scenario.model().a1, 0.6 * model.a1);
  EXPECT_DOUBLE_EQ(cases[5].scenario.disturbance.bound(), 2.0 * paper.disturbance.bound());
  for (double t : {0.3, 1.7, 4.2}) EXPECT_DOUBLE_EQ(cases[5].scenario.disturbance(t), 2.0 * paper.disturbance(t));
  EXPECT_DOUBLE_EQ(cases[6].scenario.simulation.u_max_v, 2.0);
  EXPECT_DOUBLE_EQ(cases[7].scenario.simulation.sample_time_s, 2e-3);
  ASSERT_TRUE(cases[8].scenario.simulation.sensing.has_value());
  EXPECT_NEAR(cases[8].scenario.simulation.sensing->quantisation_rad, 1.198e-6, 1e-9);
  EXPECT_FALSE(cases[0].scenario.simulation.sensing.has_value());
}

}  // namespace
}  // namespace fsmc::study
