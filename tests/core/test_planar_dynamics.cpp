// The mechanism truth against physics computed here by other routes: the lumped inertias by hand,
// the equations of motion rebuilt from the kinematics' Jacobian and its Taylor series, the
// legs meeting at one point (forward kinematics) with speeds that are the angles' derivatives
// (finite differences), the power balance with the energy computed from the state, one leg's
// small-signal step against the reduced plant with the inertia the mechanism reflects onto it,
// and the internal torque that moves nothing.
#include "fsmc/core/planar_dynamics.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <random>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/plant.hpp"
#include "fsmc/core/taylor.hpp"
#include "support/allocation_counter.hpp"
#include "support/input_error.hpp"

namespace fsmc {
namespace {

using ::testing::HasSubstr;

const ParallelRobot paper_robot{RobotGeometry::paper()};
const std::array<ServoMotorParameters, 3> paper_motors{};

//! J_i by hand: i^2 J_motor + j_load + m_p p^2 / 3 (rod about its end) + m_d p^2 / 2.
double hand_joint_inertia(const ServoMotorParameters& m, double p, double m_proximal, double m_distal) {
  return m.gear_ratio * m.gear_ratio * m.j_motor + m.j_load + m_proximal * p * p / 3.0 + 0.5 * m_distal * p * p;
}

std::array<double, 3> hand_inertias(const PlanarDynamics& mech) {
  std::array<double, 3> j{};
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    j[k] = hand_joint_inertia(mech.motor(i), 0.244, mech.parameters().proximal_mass_kg[k],
                              mech.parameters().distal_mass_kg[k]);
  }
  return j;
}

double hand_end_mass(const MechanismParameters& p) {
  return p.end_effector_mass_kg + 0.5 * (p.distal_mass_kg[0] + p.distal_mass_kg[1] + p.distal_mass_kg[2]);
}

//! T + magnetic from the state: theta' = G C' by the kinematics' Jacobian, J and m_C by hand.
double hand_stored_energy(const PlanarDynamics& mech, const MechanismState& s) {
  const Eigen::Vector3d speed = paper_robot.joint_jacobian(s.position_m) * s.velocity_m_s;
  const std::array<double, 3> j = hand_inertias(mech);
  double e = 0.5 * hand_end_mass(mech.parameters()) * s.velocity_m_s.squaredNorm();
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    e += 0.5 * j[k] * speed(i) * speed(i) + 0.5 * mech.motor(i).l_p * s.current_a[k] * s.current_a[k];
  }
  return e;
}

//! C'^T H_i C' = 2 c_2 of theta_i(C + C' tau) by the kinematics' own Taylor series.
double taylor_curvature(int leg, const Vec2& c, const Vec2& v) {
  Taylor<2> x = Taylor<2>::constant(c.x());
  Taylor<2> y = Taylor<2>::constant(c.y());
  x.c[1] = v.x();
  y.c[1] = v.y();
  return 2.0 * paper_robot.inverse_leg(leg, x, y).c[2];
}

std::string printed(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

std::array<SampleInput, 3> held(double u1, double u2, double u3) {
  return {SampleInput{.u = u1}, SampleInput{.u = u2}, SampleInput{.u = u3}};
}

TEST(PlanarDynamics, JointInertiasAndEndMassAreTheLumpedRods) {
  const PlanarDynamics mech(paper_robot, paper_motors);
  // 40^2 * 0.39 + 0.1 + 0.5 * 0.244^2 / 3 + 0.25 * 0.244^2 = 624.1248..., 1 + 3 * 0.25 kg.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(mech.joint_inertia(i), 624.1 + 0.244 * 0.244 * (0.5 / 3.0 + 0.25), 1e-12);
  EXPECT_DOUBLE_EQ(mech.end_point_mass(), 1.75);
}

TEST(PlanarDynamics, AccelerationsAreLagrangesEquationsRebuiltFromTheKinematics) {
  // M C'' = sum g_i (tau_i - J_i k_i), theta_i'' = g_i^T C'' + k_i with g from joint_jacobian and
  // k from the Taylor series of inverse_leg: a second route to what joint_states() reports.
  const PlanarDynamics mech(paper_robot, paper_motors);
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    MechanismState s = mech.rest({0.275 + 0.03 * unit(random), 0.275 + 0.03 * unit(random)});
    s.velocity_m_s = {0.3 * unit(random), 0.3 * unit(random)};
    s.current_a = {2.0 * unit(random), 2.0 * unit(random), 2.0 * unit(random)};
    const Eigen::Matrix<double, 3, 2> g = paper_robot.joint_jacobian(s.position_m);
    const std::array<double, 3> j = hand_inertias(mech);
    Eigen::Matrix2d m = hand_end_mass(mech.parameters()) * Eigen::Matrix2d::Identity();
    Vec2 f = Vec2::Zero();
    Eigen::Vector3d k;
    for (int i = 0; i < 3; ++i) {
      const auto ik = static_cast<std::size_t>(i);
      k(i) = taylor_curvature(i, s.position_m, s.velocity_m_s);
      const double tau = 40.0 * 3.41 * s.current_a[ik];
      m += j[ik] * g.row(i).transpose() * g.row(i);
      f += g.row(i).transpose() * (tau - j[ik] * k(i));
    }
    const Vec2 acceleration = m.inverse() * f;
    const std::array<Eigen::Vector3d, 3> joints = mech.joint_states(s);
    const Eigen::Vector3d theta = paper_robot.inverse(s.position_m);
    for (int i = 0; i < 3; ++i) {
      const auto ik = static_cast<std::size_t>(i);
      const double expected_acc = g.row(i).dot(acceleration) + k(i);
      EXPECT_NEAR(joints[ik](0), theta(i), 1e-15);
      EXPECT_NEAR(joints[ik](1), g.row(i).dot(s.velocity_m_s), 1e-12);
      EXPECT_NEAR(joints[ik](2), expected_acc, 1e-10 * std::max(1.0, std::abs(expected_acc)));
    }
    EXPECT_NEAR(mech.kinetic_energy(s) + mech.magnetic_energy(s), hand_stored_energy(mech, s),
                1e-12 * hand_stored_energy(mech, s));
  }
}

TEST(PlanarDynamics, LegsMeetAtTheEndPointAndTheirSpeedsAreTheAnglesDerivatives) {
  // A driven run sampled at 0.1 ms with commands that change every 10 ms (the legs disagree, so
  // the mechanism fights itself): forward kinematics of the three angles must land on the end
  // point, and theta', theta'' must be the derivatives of the sampled theta, theta' (8th-order
  // central differences on stencils that stay inside one command's hold, where theta is smooth).
  const PlanarDynamics mech(paper_robot, paper_motors, {MotorExtras{.viscous_friction = 1.0}, MotorExtras{}, MotorExtras{}});
  const double h = 1e-4;
  const int hold = 100;
  const int n = 30 * hold;
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> command(-2.0, 2.0);
  MechanismState s = mech.rest({0.27, 0.28});
  std::vector<std::array<Eigen::Vector3d, 3>> joints;
  std::array<SampleInput, 3> inputs{};
  double worst_residual = 0.0;
  double worst_meeting = 0.0;
  for (int k = 0; k <= n; ++k) {
    joints.push_back(mech.joint_states(s));
    Eigen::Vector3d theta;
    for (int i = 0; i < 3; ++i) theta(i) = joints.back()[static_cast<std::size_t>(i)](0);
    const ForwardSolution fk = paper_robot.forward(theta, mech.end_point(s) + Vec2{1e-3, -1e-3});
    ASSERT_TRUE(fk.converged) << "k = " << k;
    worst_residual = std::max(worst_residual, fk.residual_m);
    worst_meeting = std::max(worst_meeting, (fk.point_m - mech.end_point(s)).norm());
    if (k % hold == 0) inputs = held(command(random), command(random), command(random));
    s = mech.advance(s, inputs, h, k * h);
  }
  EXPECT_LT(worst_residual, 1e-15);  // m: rounding of |C - B_i| - l_i
  EXPECT_LT(worst_meeting, 1e-13);

  constexpr std::array<double, 4> c{4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0};
  const auto derivative = [&](int k, std::size_t leg, int order) {
    double sum = 0.0;
    for (int j = 1; j <= 4; ++j)
      sum += c[static_cast<std::size_t>(j - 1)] *
             (joints[static_cast<std::size_t>(k + j)][leg](order) - joints[static_cast<std::size_t>(k - j)][leg](order));
    return sum / h;
  };
  Eigen::Vector3d peak = Eigen::Vector3d::Zero();
  for (const auto& j : joints)
    for (const auto& x : j) peak = peak.cwiseMax(x.cwiseAbs());
  ASSERT_GT(peak(1), 1e-2);  // rad/s: the legs did move
  int checked = 0;
  double worst_speed = 0.0;  // relative to the peaks
  double worst_acceleration = 0.0;
  for (int k = 4; k + 4 <= n; ++k) {
    if (k % hold < 4 || k % hold > hold - 4) continue;  // the stencil would cross a command change
    for (std::size_t leg = 0; leg < 3; ++leg) {
      const Eigen::Vector3d& joint = joints[static_cast<std::size_t>(k)][leg];
      worst_speed = std::max(worst_speed, std::abs(joint(1) - derivative(k, leg, 0)) / peak(1));
      worst_acceleration = std::max(worst_acceleration, std::abs(joint(2) - derivative(k, leg, 1)) / peak(2));
    }
    ++checked;
  }
  EXPECT_GT(checked, n / 2);
  EXPECT_LT(worst_speed, 1e-8);
  EXPECT_LT(worst_acceleration, 1e-9);
  RecordProperty("worst_relative_speed_error", printed(worst_speed));
  RecordProperty("worst_relative_acceleration_error", printed(worst_acceleration));
  RecordProperty("worst_forward_residual_m", printed(worst_residual));
}

TEST(PlanarDynamics, PowerSuppliedIsLossesPlusStoredEnergyGained) {
  // Per leg, Ke = Ktp (SI) makes the back-EMF's electrical power the motor's mechanical power, so
  //   int sum v I dt = int sum Rp I^2 dt + int sum f(w) w dt + E(t) - E(0),
  // E = T + magnetic computed here from the state. Different motors per leg, friction, the
  // voltage limit and disturbance steps inside samples all on.
  std::array<ServoMotorParameters, 3> motors{};
  motors[1].k_tp = motors[1].k_e = 3.0;
  motors[2].r_p = 6.0;
  motors[2].j_load = 0.3;
  const std::array<MotorExtras, 3> extras{
      MotorExtras{.voltage_limit_v = 120.0, .viscous_friction = 2.0, .coulomb_friction = 5.0},
      MotorExtras{.viscous_friction = 1.0}, MotorExtras{.coulomb_friction = 3.0, .coulomb_smoothing = 1e-2}};
  const PlanarDynamics mech(paper_robot, motors, extras, {.end_effector_mass_kg = 2.0});
  const double h = 1e-3;
  MechanismState s = mech.rest({0.26, 0.27});
  const double e0 = hand_stored_energy(mech, s);
  // Commands that roughly agree on one end-point velocity V(t) (u_i ~ i g_i^T V, the speed loops
  // having unit gain), so that the legs move more than they fight; the disturbances disagree.
  const Eigen::Matrix<double, 3, 2> g0 = paper_robot.joint_jacobian(s.position_m);
  double worst = 0.0;
  for (int k = 0; k < 600; ++k) {
    const double t = k * h;
    const Eigen::Vector3d u = 40.0 * g0 * Vec2{0.05 * std::sin(9.0 * t), 0.04 * std::cos(5.0 * t)};
    std::array<SampleInput, 3> inputs = held(u(0), u(1), u(2) + 0.05);
    inputs[2].d_start = inputs[2].d_mid = inputs[2].d_end = k >= 200 ? 0.4 : 0.0;
    if (k == 199) inputs[2].step_offset_s = 0.37e-3, inputs[2].step_size = 0.4;  // the step at 0.19937 s
    if (k == 300) inputs[0].step_offset_s = 0.61e-3, inputs[0].step_size = 0.5;
    s = mech.advance(s, inputs, h, t);
    const EnergyLedger& l = s.ledger;
    const double imbalance = l.supplied_j - l.joule_j - l.friction_j - (hand_stored_energy(mech, s) - e0);
    worst = std::max(worst, std::abs(imbalance) / std::max(l.supplied_j, 1e-3));
    ASSERT_GE(l.joule_j, 0.0);
    ASSERT_GE(l.friction_j, 0.0);
    ASSERT_GE(l.internal_joule_j, 0.0);
  }
  EXPECT_GT(s.ledger.friction_j, 1e-2 * s.ledger.supplied_j);  // friction took a visible share
  EXPECT_LT(worst, 1e-9);
  RecordProperty("worst_relative_energy_imbalance", printed(worst));
  RecordProperty("friction_share", printed(s.ledger.friction_j / s.ledger.supplied_j));
}

TEST(PlanarDynamics, OneLegsSmallSignalStepIsTheReducedPlantWithTheReflectedInertia) {
  // Leg k powered alone, the others open-circuit and free, no friction: for small motions the
  // leg is its reduced plant with the joint inertia 1 / (g_k^T M^-1 g_k), M built here from
  // joint_jacobian and the inertias by hand. The leg's own J_k would be tens of percent off.
  const double h = 1e-3;
  const int n = 60;
  const double u = 0.05;  // V: theta moves ~1e-4 rad, the pose ~30 um
  double worst = 0.0;  // relative to the final |theta - theta0| and |theta'|
  for (const Vec2& pose : {Vec2{0.25, 0.25}, Vec2{0.275, 0.275}, Vec2{0.30, 0.30}}) {
    for (int leg = 0; leg < 3; ++leg) {
      std::array<bool, 3> powered{false, false, false};
      powered[static_cast<std::size_t>(leg)] = true;
      const PlanarDynamics mech(paper_robot, paper_motors, {}, {}, powered);
      const Eigen::Matrix<double, 3, 2> g = paper_robot.joint_jacobian(pose);
      const std::array<double, 3> j = hand_inertias(mech);
      Eigen::Matrix2d m = hand_end_mass(mech.parameters()) * Eigen::Matrix2d::Identity();
      for (int i = 0; i < 3; ++i) m += j[static_cast<std::size_t>(i)] * g.row(i).transpose() * g.row(i);
      const Vec2 gk = g.row(leg).transpose();
      const double j_effective = 1.0 / gk.dot(m.inverse() * gk);
      EXPECT_NEAR(mech.effective_inertia(leg, pose), j_effective, 1e-12 * j_effective);

      ServoMotorParameters reflected = paper_motors[0];
      reflected.j_load = j_effective - reflected.gear_ratio * reflected.gear_ratio * reflected.j_motor;
      const DiscretePlant plant = DiscretePlant::discretise(reduced_plant(reflected), h);
      ServoMotorParameters own = paper_motors[0];
      own.j_load = j[static_cast<std::size_t>(leg)] - own.gear_ratio * own.gear_ratio * own.j_motor;
      const DiscretePlant own_plant = DiscretePlant::discretise(reduced_plant(own), h);

      MechanismState s = mech.rest(pose);
      std::array<SampleInput, 3> inputs{};
      inputs[static_cast<std::size_t>(leg)].u = u;
      const double theta0 = mech.joint_states(s)[static_cast<std::size_t>(leg)](0);
      Eigen::Vector3d x = Eigen::Vector3d::Zero();
      Eigen::Vector3d x_own = Eigen::Vector3d::Zero();
      std::vector<Eigen::Vector3d> expected;
      std::vector<Eigen::Vector2d> measured;  // theta - theta0, theta'
      for (int k = 0; k < n; ++k) {
        s = mech.advance(s, inputs, h);
        x = plant.step(x, u, 0.0, 0.0, 0.0);
        x_own = own_plant.step(x_own, u, 0.0, 0.0, 0.0);
        const Eigen::Vector3d joint = mech.joint_states(s)[static_cast<std::size_t>(leg)];
        expected.push_back(x);
        measured.push_back({joint(0) - theta0, joint(1)});
        EXPECT_EQ(s.current_a[static_cast<std::size_t>((leg + 1) % 3)], 0.0);
      }
      for (std::size_t k = 0; k < expected.size(); ++k) {
        worst = std::max(worst, std::abs(measured[k](0) - expected[k](0)) / std::abs(x(0)));
        worst = std::max(worst, std::abs(measured[k](1) - expected[k](1)) / std::abs(x(1)));
      }
      EXPECT_LT(worst, 1e-4) << "leg " << leg << " at " << pose.transpose();
      // The leg's own inertia lags differently: 100x the tolerance off (the speed loop hides most).
      EXPECT_GT(std::abs(x_own(0) - x(0)), 1e-2 * std::abs(x(0)));
    }
  }
  RecordProperty("worst_relative_error", printed(worst));
}

TEST(PlanarDynamics, EffectiveInertiaIsOneAndAQuarterToNearlyTwiceTheLegsOwnAlongThePapersMotion) {
  // DESIGN.md: 1.25-1.8x from (250, 250) to (300, 300) mm. Exact identity for any pose:
  // sum_i J_i / J_eff,i = tr(M^-1 (M - m_C 1)) = 2 - m_C tr(M^-1).
  const PlanarDynamics mech(paper_robot, paper_motors);
  double lowest = 1e9;
  double highest = 0.0;
  for (int step = 0; step <= 50; ++step) {
    const double a = 0.25 + 0.001 * step;
    const Vec2 c{a, a};
    double sum = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double ratio = mech.effective_inertia(i, c) / mech.joint_inertia(i);
      lowest = std::min(lowest, ratio);
      highest = std::max(highest, ratio);
      sum += 1.0 / ratio;
    }
    EXPECT_NEAR(sum, 2.0 - mech.end_point_mass() * mech.mass_matrix(c).inverse().trace(), 1e-12);
  }
  EXPECT_GT(lowest, 1.24);
  EXPECT_LT(highest, 1.82);
  RecordProperty("effective_inertia_ratio_range", printed(lowest) + " .. " + printed(highest));
}

TEST(PlanarDynamics, TheInternalTorqueMovesNothingAndCostsItsCopperLoss) {
  const PlanarDynamics mech(paper_robot, paper_motors);
  MechanismState s = mech.rest({0.28, 0.26});
  const InternalTorque probe = mech.internal_torque(s);
  const Eigen::Matrix<double, 3, 2> g = paper_robot.joint_jacobian(s.position_m);
  EXPECT_NEAR(probe.direction.norm(), 1.0, 1e-15);
  EXPECT_LT((g.transpose() * probe.direction).norm(), 1e-12 * g.norm());
  // Currents whose torques lie along n, at rest: no joint accelerates, all of it is internal.
  const double squeeze = 50.0;  // N m
  for (std::size_t i = 0; i < 3; ++i) s.current_a[i] = squeeze * probe.direction(static_cast<Eigen::Index>(i)) / (40.0 * 3.41);
  for (const Eigen::Vector3d& joint : mech.joint_states(s)) EXPECT_NEAR(joint(2), 0.0, 1e-14);
  const InternalTorque internal = mech.internal_torque(s);
  EXPECT_NEAR(internal.torque_n_m, squeeze, 1e-12 * squeeze);
  const double joule = 5.09 * (s.current_a[0] * s.current_a[0] + s.current_a[1] * s.current_a[1] +
                               s.current_a[2] * s.current_a[2]);
  EXPECT_NEAR(internal.joule_power_w, joule, 1e-12 * joule);
  // Torques that move the end point (tau = G f, orthogonal to n) have no internal part.
  const Eigen::Vector3d moving = g * Vec2{30.0, -20.0};
  for (std::size_t i = 0; i < 3; ++i) s.current_a[i] = moving(static_cast<Eigen::Index>(i)) / (40.0 * 3.41);
  EXPECT_NEAR(mech.internal_torque(s).torque_n_m, 0.0, 1e-12 * moving.norm());
}

TEST(PlanarDynamics, AnUnpoweredLegCarriesNoCurrentAndIsMovedByTheOthers) {
  const PlanarDynamics mech(paper_robot, paper_motors, {}, {}, {true, false, true});
  MechanismState s = mech.rest({0.27, 0.27});
  s.current_a[1] = 3.0;  // an open winding: ignored
  for (int k = 0; k < 50; ++k) s = mech.advance(s, held(1.0, 5.0, -1.0), 1e-3);
  EXPECT_EQ(s.current_a[1], 0.0);
  EXPECT_DOUBLE_EQ(mech.magnetic_energy(s),
                   0.5 * 0.03837 * (s.current_a[0] * s.current_a[0] + s.current_a[2] * s.current_a[2]));
  EXPECT_GT(std::abs(mech.joint_states(s)[1](1)), 1e-3);  // rad/s
}

TEST(PlanarDynamics, AdvanceAndJointStatesAllocateNothing) {
  const PlanarDynamics mech(paper_robot, paper_motors,
                       {MotorExtras{.voltage_limit_v = 100.0, .coulomb_friction = 1.0}, MotorExtras{}, MotorExtras{}});
  MechanismState s = mech.rest({0.27, 0.27});
  std::array<SampleInput, 3> inputs = held(0.5, -0.5, 0.2);
  inputs[1].step_offset_s = 0.3e-3;
  inputs[1].step_size = 0.1;
  test::AllocationCounter counter;
  double sum = 0.0;
  for (int k = 0; k < 100; ++k) {
    s = mech.advance(s, inputs, 1e-3, k * 1e-3);
    sum += mech.joint_states(s)[0](2) + mech.internal_torque(s).torque_n_m;
  }
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(PlanarDynamics, SingularOrUnreachablePosesThrowNeverNaN) {
  const PlanarDynamics mech(paper_robot, paper_motors);
  EXPECT_THAT(test::input_error_of([&] { (void)mech.rest({0.6, 0.25}); }), HasSubstr("leg 1"));
  // Flung towards leg 1's full stretch (488 mm from A1): the integration stops at the pose.
  MechanismState s = mech.rest({0.47, 0.25});
  s.velocity_m_s = {30.0, 0.0};
  try {
    for (int k = 0; k < 10; ++k) s = mech.advance(s, held(0.0, 0.0, 0.0), 1e-3, 2.0 + k * 1e-3);
    ADD_FAILURE() << "expected SimulationDiverged";
  } catch (const SimulationDiverged& e) {
    EXPECT_EQ(e.leg(), 1);
    EXPECT_GE(e.time_s(), 2.0);
    EXPECT_THAT(e.what(), HasSubstr("leg 1"));
  }
  EXPECT_THROW((void)mech.advance(s, held(0.0, 0.0, 0.0), 0.0), InputError);
}

TEST(PlanarDynamics, ValidationNamesTheField) {
  EXPECT_THAT(test::input_error_of([] { validate(MechanismParameters{.distal_mass_kg = {0.5, -1.0, 0.5}}); }),
              HasSubstr("mechanism.distal_mass_kg[1]"));
  EXPECT_THAT(test::input_error_of([] { validate(MechanismParameters{.end_effector_mass_kg = std::numeric_limits<double>::quiet_NaN()}, "truth"); }),
              HasSubstr("truth.end_effector_mass_kg"));
  std::array<ServoMotorParameters, 3> motors{};
  motors[2].r_p = 0.0;
  EXPECT_THAT(test::input_error_of([&] { PlanarDynamics m(paper_robot, motors); }), HasSubstr("motors[2].r_p"));
  EXPECT_THAT(test::input_error_of([] {
                PlanarDynamics m(paper_robot, paper_motors, {MotorExtras{}, MotorExtras{.viscous_friction = -1.0}, MotorExtras{}});
              }),
              HasSubstr("extras[1].viscous_friction"));
  EXPECT_THAT(test::input_error_of([] { PlanarDynamics m(paper_robot, paper_motors, {}, {}, {true, true, true}, {.relative_tolerance = 0.0}); }),
              HasSubstr("integration.relative_tolerance"));
  EXPECT_THAT(test::input_error_of([] { (void)PlanarDynamics(paper_robot, paper_motors).joint_inertia(3); }), HasSubstr("leg index 3"));
}

}  // namespace
}  // namespace fsmc
