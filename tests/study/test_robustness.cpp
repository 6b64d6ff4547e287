#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fsmc/core/errors.hpp"
#include "fsmc/study/experiments.hpp"
#include "fsmc/study/robustness.hpp"
#include "support/enum_table_checks.hpp"

namespace fsmc::study {
namespace {

Scenario mechanism_paper() {
  Scenario s = Scenario::paper();
  s.truth.kind = TruthKind::mechanism;
  s.truth.extras = {MotorExtras{.viscous_friction = 0.01, .coulomb_friction = 0.1}, MotorExtras{.viscous_friction = 0.01, .coulomb_friction = 0.1},
                    MotorExtras{.viscous_friction = 0.01, .coulomb_friction = 0.1}};
  return s;
}

ThirdOrderPlant perturbed(ThirdOrderPlant p) {
  p.b0 *= 0.64;
  p.a1 *= 0.64;
  return p;
}

TEST(RobustnessCases, PlantCasesChangeTheTruthAndModelCasesOnlyTheModel) {
  const Scenario paper = mechanism_paper();
  const ThirdOrderPlant model = perturbed(paper.plant);
  const auto cases = robustness_cases(paper, model);
  std::vector<std::string> names;
  for (const auto& c : cases) names.push_back(c.name);
  EXPECT_THAT(names, ::testing::ElementsAre("nominal", "inertia_x0.5", "inertia_x2", "friction_x3", "amplifier_+20",
                                            "amplifier_-20", "delay_1", "voltage_limit", "actuator_limit", "period_2ms",
                                            "position_only", "disturbance_x2", "model_+20", "model_-20"));
  // One case per JudgingCase, at its index, named as to_string names it.
  test::check_enum_table<JudgingCase>();
  test::check_enum_table<CaseFamily>();
  test::check_enum_table<Experiment>();
  ASSERT_EQ(cases.size(), all_judging_cases.size());
  for (JudgingCase id : all_judging_cases) {
    EXPECT_TRUE(cases[index_of(id)].judging == id) << to_string(id);
    EXPECT_EQ(cases[index_of(id)].name, to_string(id));
  }
  for (const auto& c : cases) {
    EXPECT_NO_THROW(validate(c.scenario)) << c.name;
    EXPECT_EQ(c.scenario.truth.kind, TruthKind::mechanism) << c.name;
    // Every controller keeps its design: the identified model, except where the model is the case.
    if (c.family != CaseFamily::model) {
      EXPECT_EQ(c.scenario.model().b0, model.b0) << c.name;
    }
  }
  const auto by_name = [&](const std::string& name) -> const Scenario& {
    for (const auto& c : cases)
      if (c.name == name) return c.scenario;
    throw std::logic_error(name);
  };
  const ServoMotorParameters& motor = paper.servo();
  EXPECT_DOUBLE_EQ(by_name("inertia_x2").truth_motors()[1].j_motor, 2.0 * motor.j_motor);
  EXPECT_DOUBLE_EQ(by_name("inertia_x0.5").truth.mechanism.end_effector_mass_kg, 0.5 * paper.truth.mechanism.end_effector_mass_kg);
  EXPECT_DOUBLE_EQ(by_name("friction_x3").truth.extras[2].coulomb_friction, 0.3);
  EXPECT_DOUBLE_EQ(by_name("amplifier_-20").truth_motors()[0].k_a, 0.8 * motor.k_a);
  EXPECT_EQ(by_name("delay_1").simulation.delay_samples, 1);
  EXPECT_TRUE(by_name("voltage_limit").truth.extras[0].voltage_limit_v.has_value());
  EXPECT_DOUBLE_EQ(by_name("disturbance_x2").disturbance.bound(), 2.0 * paper.disturbance.bound());
  // The encoder's quantum comes from the scenario: 2 pi / (counts x its own gear ratio).
  Scenario geared = paper;
  geared.motor->gear_ratio = 80.0;
  const auto sensed = robustness_cases(geared, model);
  const Scenario& position_only = sensed[index_of(JudgingCase::position_only)].scenario;
  EXPECT_NEAR(position_only.simulation.sensing->quantisation_rad, 2.0 * 3.141592653589793 / 131072.0 / 80.0, 1e-15);
  // Its noise seed is an option, fixed by default.
  EXPECT_EQ(position_only.simulation.sensing->seed, RobustnessOptions{}.sensing_seed);
  const auto reseeded = robustness_cases(paper, model, {.sensing_seed = 5});
  EXPECT_EQ(reseeded[index_of(JudgingCase::position_only)].scenario.simulation.sensing->seed, 5u);
  // The model cases change the model only: the truth is the nominal one.
  EXPECT_DOUBLE_EQ(by_name("model_+20").model().b0, 0.8 * model.b0);
  EXPECT_EQ(by_name("model_+20").truth_motors()[0].j_motor, motor.j_motor);
}

TEST(MonteCarloCases, DrawEveryLegInItsRangeReproducibly) {
  const Scenario paper = mechanism_paper();
  const MonteCarloRanges ranges;
  const auto a = monte_carlo_cases(paper, paper.plant, 20, 7, ranges);
  const auto b = monte_carlo_cases(paper, paper.plant, 20, 7, ranges);
  const auto c = monte_carlo_cases(paper, paper.plant, 20, 8, ranges);
  ASSERT_EQ(a.size(), 20u);
  bool legs_differ = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto motors = a[i].scenario.truth_motors();
    for (std::size_t leg = 0; leg < 3; ++leg) {
      const double inertia = motors[leg].j_motor / paper.servo().j_motor;
      EXPECT_GE(inertia, ranges.inertia_low);
      EXPECT_LT(inertia, ranges.inertia_high);
      const double gain = motors[leg].k_a / paper.servo().k_a;
      EXPECT_GE(gain, ranges.amplifier_low);
      EXPECT_LT(gain, ranges.amplifier_high);
      EXPECT_DOUBLE_EQ(motors[leg].k_e / motors[leg].k_tp, paper.servo().k_e / paper.servo().k_tp);  // Ke follows Ktp
      EXPECT_EQ(motors[leg].j_motor, b[i].scenario.truth_motors()[leg].j_motor);  // the same seed, the same truths
    }
    legs_differ = legs_differ || motors[0].j_motor != motors[1].j_motor;
    EXPECT_NO_THROW(validate(a[i].scenario));
    EXPECT_EQ(a[i].family, CaseFamily::monte_carlo);
    EXPECT_FALSE(a[i].judging) << "a drawn truth is no judging case";
  }
  EXPECT_TRUE(legs_differ) << "each leg is drawn on its own";
  EXPECT_NE(a[0].scenario.truth_motors()[0].j_motor, c[0].scenario.truth_motors()[0].j_motor);
  EXPECT_NE(a[0].scenario.disturbance(2.0), a[1].scenario.disturbance(2.0)) << "each truth its own disturbance";
}

}  // namespace
}  // namespace fsmc::study
