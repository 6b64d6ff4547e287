// The truths through the sampled loop (run, simulate_robot): what each one must be by physics,
// independently of how it is integrated. The truths' own physics (power balance, reflected
// inertia, integrator accuracy) is tested in test_mechanism.cpp, test_servo_motor.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "support/enum_table_checks.hpp"
#include "fsmc/core/errors.hpp"
#include "fsmc/core/mechanism_truth.hpp"
#include "fsmc/core/reduced_truth.hpp"
#include "fsmc/core/scenario.hpp"
#include "support/input_error.hpp"

namespace fsmc {
namespace {

using ::testing::HasSubstr;

Scenario short_paper(TruthKind kind) {
  Scenario s = Scenario::paper();
  s.task_motion().end_m = Vec2(0.26, 0.262);
  s.task_motion().duration_s = 1.0;
  s.task_motion().rest_before_s = 0.1;
  s.task_motion().rest_after_s = 0.2;
  s.truth.kind = kind;
  return s;
}

TEST(Truth, KindsAreNamedAndParsedBack) {
  test::check_enum_table<TruthKind>();
  EXPECT_EQ(test::input_error_of([] { (void)parse_enum<TruthKind>("rigid", "truth.kind"); }),
            "truth.kind: expected reduced, motor or mechanism, got 'rigid'");
}

TEST(Truth, TheMotorTruthWithItsExtrasOffIsTheReducedPlant) {
  // The full-order servo without friction or limits is exactly third order: the same run to the
  // integrator's tolerance, for a law that chatters (classic) and one that does not (fuzzy).
  for (ControllerKind controller : {ControllerKind::classic, ControllerKind::fuzzy}) {
    const RunResult reduced = run(short_paper(TruthKind::reduced), controller);
    const RunResult motor = run(short_paper(TruthKind::motor), controller);
    for (std::size_t leg = 0; leg < 3; ++leg)
      for (std::size_t k = 0; k < reduced.trace.size(); k += 50)
        EXPECT_NEAR(motor.trace.legs[leg].position[k], reduced.trace.legs[leg].position[k], 1e-9)
            << to_string(controller) << " leg " << leg << " k " << k;
  }
}

TEST(Truth, TheMechanismsLegsMeetAtOneEndPointForTheWholeRun) {
  const RunResult r = run(short_paper(TruthKind::mechanism), ControllerKind::fuzzy);
  ASSERT_EQ(r.trace.leg_mismatch_m.size(), r.trace.size());
  EXPECT_LT(*std::max_element(r.trace.leg_mismatch_m.begin(), r.trace.leg_mismatch_m.end()), 1e-12);
  EXPECT_EQ(r.trace.unconverged_end_points, 0u);
  EXPECT_EQ(r.trace.truth, TruthKind::mechanism);
  // Independent legs with different errors do not meet: the same run on the reduced truth.
  const RunResult apart = run(short_paper(TruthKind::reduced), ControllerKind::classic);
  EXPECT_GT(apart.metrics.max_leg_mismatch_mm, 1e3 * 1e-9);
  EXPECT_EQ(apart.metrics.internal_torque_rms_nm, 0.0);
}

TEST(Truth, TheMechanismReportsTheInternalTorqueThreeActuatorsProduce) {
  const RunResult r = run(short_paper(TruthKind::mechanism), ControllerKind::fuzzy);
  ASSERT_EQ(r.trace.internal_torque_nm.size(), r.trace.size());
  // d(t) reaches the three amplifiers alike; its part along the internal direction moves nothing,
  // so no leg's error sees it and no controller cancels it: it stays as internal torque.
  EXPECT_GT(r.metrics.internal_torque_rms_nm, 0.0);
  EXPECT_GT(r.metrics.internal_joule_j, 0.0);
  // Without a disturbance, three consistent references and a smooth law leave little to fight over.
  Scenario calm = short_paper(TruthKind::mechanism);
  calm.disturbance = Disturbance{};
  const RunResult quiet = run(calm, ControllerKind::fuzzy);
  EXPECT_LT(quiet.metrics.internal_torque_rms_nm, 0.1 * r.metrics.internal_torque_rms_nm);
}

TEST(Truth, TheMechanismRefusesLegsThatStartApart) {
  Scenario s = short_paper(TruthKind::mechanism);
  s.simulation.initial_error = Eigen::Vector3d(1e-3, 0.0, 0.0);
  EXPECT_THAT([&] { validate(s); }, ::testing::ThrowsMessage<InputError>(HasSubstr("simulation.initial_error")));
  const std::unique_ptr<Truth> truth = make_truth(short_paper(TruthKind::mechanism));
  const ParallelRobot robot(s.geometry());
  const Eigen::Vector3d theta = robot.inverse(s.task_motion().start_m);
  JointStates start(3);
  for (std::size_t leg = 0; leg < 3; ++leg) start[leg] = Eigen::Vector3d(theta[static_cast<int>(leg)], 0.0, 0.0);
  EXPECT_NO_THROW(truth->reset(start, s.task_motion().start_m));
  start[1][0] += 1e-3;
  EXPECT_THAT([&] { truth->reset(start, s.task_motion().start_m); }, ::testing::ThrowsMessage<InputError>(HasSubstr("leg 2")));
}

TEST(Truth, TheDisturbanceReachesAMotorAsVoltsOfTheNominalServo) {
  const Scenario s = short_paper(TruthKind::motor);
  EXPECT_DOUBLE_EQ(make_truth(s)->disturbance_scale(), 1.0 / reduced_plant(s.servo()).b0);
  EXPECT_EQ(make_truth(short_paper(TruthKind::reduced))->disturbance_scale(), 1.0);
}

// What a plant-only truth adds (PlantInputExtras), each against its closed form.
namespace plant_input {

//! A rate plant (y''' + a2 y'' + a1 y' = b0 u) and inputs for `samples` samples of h = 1 ms.
const ThirdOrderPlant rate{.a0 = 0.0, .a1 = 400.0, .a2 = 40.0, .b0 = 4000.0};

std::vector<double> speeds(ReducedTruth& truth, const std::vector<double>& u) {
  const std::array<Eigen::Vector3d, 1> rest{Eigen::Vector3d::Zero()};
  truth.reset(rest, Vec2::Zero());
  std::vector<double> out;
  for (const double uk : u) {
    const std::array<SampleInput, 1> input{SampleInput{.u = uk}};
    truth.advance(input);
    out.push_back(truth.joint_states()[0][1]);
  }
  return out;
}

}  // namespace plant_input

TEST(PlantInputExtras, TheLimitClipsTheInput) {
  using namespace plant_input;
  // 20 V against a 12 V limit is 12 V.
  ReducedTruth limited(rate, 1e-3, 1, PlantInputExtras{.voltage_limit_v = 12.0});
  ReducedTruth twelve(rate, 1e-3, 1);
  EXPECT_EQ(speeds(limited, std::vector<double>(200, 20.0)), speeds(twelve, std::vector<double>(200, 12.0)));
}

}  // namespace
}  // namespace fsmc
