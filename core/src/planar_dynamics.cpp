#include "fsmc/core/planar_dynamics.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include <Eigen/Geometry>  // cross
#include <Eigen/LU>        // determinant

#include "fsmc/core/errors.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc {
// Named, not anonymous: the unity build joins core's sources, and PlanarDynamics::Dynamics holds a
// LegMotion.
namespace mechanism_detail {

constexpr std::size_t mechanism_leg_count = 3;
// |g_x x g_y| below this fraction of |g_x| |g_y|: the three legs' Jacobian has lost rank (a
// forward singularity), the internal direction is undefined and the end point is not held.
constexpr double rank_tolerance = 1e-9;

//! Leg i's motion at (C, C'), by the elbow point instead of angles (no trigonometry on the hot
//! path): B_i lies at a = (p^2 - l^2 + r^2) / (2 r) along A_i C and h = sqrt(p^2 - a^2) off it,
//! on the elbow's side (theta = phi + elbow beta, p cos beta = a, p sin beta = h). With
//! b = B_i - A_i = p u, e = C - B_i, and |e|^2 = l^2 differentiated twice:
//!   theta' = g^T C', g = e / (b x e);
//!   theta'' = g^T C'' + k, k = (theta'^2 e.b + |C' - theta' b_perp|^2) / (b x e).
struct LegMotion {
  Vec2 gradient{0.0, 0.0};  // g_i
  double speed = 0.0;       // theta_i'
  double curvature = 0.0;   // k_i = C'^T H_i C'
  bool reachable = false;   // within reach and |sin| of the angle at B_i above the tolerance
};

//! tolerance: the robot's singularity tolerance on |sin| of the elbow angle; below it (or out of
//! reach) the motion is left zero and `reachable` false. Two square roots and two divisions:
//! this runs 3 times per derivative.
LegMotion leg_motion(const LegGeometry& leg, const Vec2& c, const Vec2& v, double tolerance) {
  const Vec2 d = c - leg.base_m;
  const double r2 = d.squaredNorm();
  const double r = std::sqrt(r2);
  const double p = leg.proximal_m;
  const double l = leg.distal_m;
  const double inv_r = 1.0 / r;
  const double a = 0.5 * (p * p - l * l + r2) * inv_r;
  const double h2 = p * p - a * a;
  LegMotion m;
  if (!(h2 > 0.0)) return m;  // out of reach, C on A_i or not finite
  const double h = std::sqrt(h2);
  m.reachable = r * h >= tolerance * p * l;  // sin of the elbow angle = r h / (p l)
  if (!m.reachable) return m;
  const Vec2 b = (a * d + leg.elbow * h * Vec2{-d.y(), d.x()}) * inv_r;
  const Vec2 e = d - b;
  const double inv_cross = 1.0 / (b.x() * e.y() - b.y() * e.x());
  m.gradient = e * inv_cross;
  m.speed = m.gradient.dot(v);
  const Vec2 relative = v - m.speed * Vec2{-b.y(), b.x()};  // C' - B_i'
  m.curvature = (m.speed * m.speed * e.dot(b) + relative.squaredNorm()) * inv_cross;
  return m;
}

std::string at_time(double time_s) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, " at t = %.6g s", time_s);
  return buffer;
}

std::array<FullOrderMotor, 3> validated_motors(const std::array<ServoMotorParameters, 3>& motors,
                                               const std::array<MotorExtras, 3>& extras) {
  for (std::size_t i = 0; i < mechanism_leg_count; ++i) {
    validate(motors[i], "motors[" + std::to_string(i) + "]");
    validate(extras[i], "extras[" + std::to_string(i) + "]");
  }
  return {FullOrderMotor(motors[0], extras[0]), FullOrderMotor(motors[1], extras[1]),
          FullOrderMotor(motors[2], extras[2])};
}

// The flat ODE state: C, C', I_1..3, then the four ledgers.
constexpr std::size_t state_size = 11;
using OdeState = std::array<double, state_size>;

}  // namespace mechanism_detail

using namespace mechanism_detail;

void validate(const MechanismParameters& parameters, const std::string& field) {
  for (std::size_t i = 0; i < mechanism_leg_count; ++i) {
    const std::string k = "[" + std::to_string(i) + "]";
    require_non_negative(parameters.proximal_mass_kg[i], field + ".proximal_mass_kg" + k);
    require_non_negative(parameters.distal_mass_kg[i], field + ".distal_mass_kg" + k);
  }
  require_non_negative(parameters.end_effector_mass_kg, field + ".end_effector_mass_kg");
}

struct PlanarDynamics::Dynamics {
  std::array<LegMotion, 3> legs;
  std::array<double, 3> motor_speed{};  // w_i = i theta_i', motor side
  std::array<double, 3> friction{};     // f(w_i), motor side
  std::array<double, 3> current{};      // I_i, 0 for an unpowered leg
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();     // tau_i, slow side
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // n, G^T n = 0
  Vec2 acceleration{0.0, 0.0};                          // C''
};

PlanarDynamics::PlanarDynamics(ParallelRobot robot, std::array<ServoMotorParameters, 3> motors,
                     std::array<MotorExtras, 3> extras, MechanismParameters parameters,
                     std::array<bool, 3> powered, OdeSampleOptions integration)
    : robot_(std::move(robot)),
      motors_(validated_motors(motors, extras)),
      parameters_(parameters),
      powered_(powered),
      integration_(integration) {
  validate(parameters_);
  validate(integration_);
  end_point_mass_ = parameters_.end_effector_mass_kg;
  for (std::size_t i = 0; i < mechanism_leg_count; ++i) {
    const ServoMotorParameters& m = motors_[i].parameters();
    const double p = robot_.geometry().legs[i].proximal_m;
    // i^2 J_motor + j_load + rod about its end + half the distal link at the elbow.
    joint_inertia_[i] = m.gear_ratio * m.gear_ratio * m.j_motor + m.j_load +
                        parameters_.proximal_mass_kg[i] * p * p / 3.0 + 0.5 * parameters_.distal_mass_kg[i] * p * p;
    end_point_mass_ += 0.5 * parameters_.distal_mass_kg[i];
    current_per_torque_[i] = 1.0 / (m.gear_ratio * m.k_tp);  // I = tau / (i Ktp)
  }
}

std::size_t PlanarDynamics::index(int leg) {
  if (leg < 0 || leg >= static_cast<int>(mechanism_leg_count)) {
    throw InputError("leg index " + std::to_string(leg) + " is outside 0..2");
  }
  return static_cast<std::size_t>(leg);
}

PlanarDynamics::Dynamics PlanarDynamics::evaluate(const Vec2& c, const Vec2& v, const std::array<double, 3>& current,
                                        double time_s) const {
  Dynamics dyn;
  Eigen::Matrix2d mass = end_point_mass_ * Eigen::Matrix2d::Identity();
  Vec2 force = Vec2::Zero();
  Eigen::Vector3d gx = Eigen::Vector3d::Zero();  // G e_x and G e_y, the Jacobian's columns
  Eigen::Vector3d gy = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < mechanism_leg_count; ++i) {
    const LegMotion& m = dyn.legs[i] = leg_motion(robot_.geometry().legs[i], c, v, robot_.singularity_tolerance());
    if (!m.reachable) {
      const int leg = static_cast<int>(i);
      const std::string why = robot_.describe(leg, c, robot_.leg_reach(leg, c));
      throw SimulationDiverged("leg " + std::to_string(i + 1) + ": " +
                                   (why.empty() ? "the end point reached a singular pose" : why) + at_time(time_s),
                               time_s, leg + 1);
    }
    const FullOrderMotor& motor = motors_[i];
    const double gear = motor.parameters().gear_ratio;
    dyn.motor_speed[i] = gear * m.speed;
    dyn.friction[i] = motor.friction_torque(dyn.motor_speed[i]);
    dyn.current[i] = powered_[i] ? current[i] : 0.0;
    dyn.torque(static_cast<Eigen::Index>(i)) = gear * (motor.parameters().k_tp * dyn.current[i] - dyn.friction[i]);
    // M = sum J_i g_i g_i^T + m_C 1,  M C'' = sum g_i (tau_i - J_i k_i).
    const double j = joint_inertia_[i];
    mass += j * m.gradient * m.gradient.transpose();
    force += m.gradient * (dyn.torque(static_cast<Eigen::Index>(i)) - j * m.curvature);
    gx(static_cast<Eigen::Index>(i)) = m.gradient.x();
    gy(static_cast<Eigen::Index>(i)) = m.gradient.y();
  }
  const Eigen::Vector3d n = gx.cross(gy);
  const double n2 = n.squaredNorm();
  if (!(n2 > rank_tolerance * rank_tolerance * gx.squaredNorm() * gy.squaredNorm())) {
    throw SimulationDiverged("the three legs' Jacobian lost rank (a forward singularity) at (" +
                                 format_number(c.x() * 1e3) + ", " + format_number(c.y() * 1e3) + ") mm" +
                                 at_time(time_s),
                             time_s, 0);
  }
  dyn.direction = n / std::sqrt(n2);
  // M is symmetric positive definite (m_C > 0 or G of full rank, checked above): its adjugate.
  const double det = mass(0, 0) * mass(1, 1) - mass(0, 1) * mass(1, 0);
  dyn.acceleration = Vec2{mass(1, 1) * force.x() - mass(0, 1) * force.y(),
                          mass(0, 0) * force.y() - mass(1, 0) * force.x()} /
                     det;
  return dyn;
}

MechanismState PlanarDynamics::rest(const Vec2& c0) const {
  (void)robot_.inverse(c0);  // InputError naming the leg when c0 is unreachable or singular
  MechanismState state;
  state.position_m = c0;
  (void)evaluate(c0, Vec2::Zero(), state.current_a, 0.0);  // and the forward singularity
  return state;
}

MechanismState PlanarDynamics::advance(const MechanismState& state, const std::array<SampleInput, 3>& inputs,
                                  double sample_time_s, double start_time_s) const {
  require_positive(sample_time_s, "sample_time_s");
  const double h = sample_time_s;
  auto system = [&](const OdeState& x, OdeState& dx, double tau, double piece_start) {
    const Dynamics dyn = evaluate({x[0], x[1]}, {x[2], x[3]}, {x[4], x[5], x[6]}, start_time_s + tau);
    dx[0] = x[2];
    dx[1] = x[3];
    dx[2] = dyn.acceleration.x();
    dx[3] = dyn.acceleration.y();
    const double tau_internal = dyn.direction.dot(dyn.torque);
    double supplied = 0.0;
    double joule = 0.0;
    double friction = 0.0;
    double internal = 0.0;
    for (std::size_t i = 0; i < mechanism_leg_count; ++i) {
      const ServoMotorParameters& p = motors_[i].parameters();
      const double w = dyn.motor_speed[i];
      const double current = dyn.current[i];
      double di = 0.0;  // an open winding: I stays 0
      if (powered_[i]) {
        // v = Ka (Kpre (u + d - Kv w) - Ki I), clipped;  Lp I' = v - Rp I - Ke w.
        const double w_in = inputs[i].u + disturbance_on_piece(inputs[i], tau, h, piece_start);
        const double v = motors_[i].amplifier_voltage(w, current, w_in);
        di = (v - p.r_p * current - p.k_e * w) / p.l_p;
        supplied += v * current;
        joule += p.r_p * current * current;
      }
      dx[4 + i] = di;
      friction += dyn.friction[i] * w;
      const double i_internal = tau_internal * dyn.direction(static_cast<Eigen::Index>(i)) * current_per_torque_[i];
      internal += p.r_p * i_internal * i_internal;
    }
    dx[7] = supplied;
    dx[8] = joule;
    dx[9] = friction;
    dx[10] = internal;
  };

  const EnergyLedger& e = state.ledger;
  OdeState x{state.position_m.x(), state.position_m.y(), state.velocity_m_s.x(), state.velocity_m_s.y(),
             powered_[0] ? state.current_a[0] : 0.0, powered_[1] ? state.current_a[1] : 0.0,
             powered_[2] ? state.current_a[2] : 0.0, e.supplied_j, e.joule_j, e.friction_j, e.internal_joule_j};
  integrate_sample(system, x, inputs, h, integration_);
  for (const double value : x) {
    if (!std::isfinite(value)) {
      throw SimulationDiverged("the mechanism's state left the finite numbers in the sample" + at_time(start_time_s),
                               start_time_s, 0);
    }
  }
  MechanismState next;
  next.position_m = {x[0], x[1]};
  next.velocity_m_s = {x[2], x[3]};
  next.current_a = {x[4], x[5], x[6]};
  next.ledger = {.supplied_j = x[7], .joule_j = x[8], .friction_j = x[9], .internal_joule_j = x[10]};
  return next;
}

std::array<Eigen::Vector3d, 3> PlanarDynamics::joint_states(const MechanismState& state) const {
  const Eigen::Vector3d theta = robot_.inverse(state.position_m);  // InputError when unreachable
  const Dynamics dyn = evaluate(state.position_m, state.velocity_m_s, state.current_a, 0.0);
  std::array<Eigen::Vector3d, 3> joints;
  for (std::size_t i = 0; i < mechanism_leg_count; ++i) {
    const LegMotion& m = dyn.legs[i];
    joints[i] = {theta(static_cast<Eigen::Index>(i)), m.speed, m.gradient.dot(dyn.acceleration) + m.curvature};
  }
  return joints;
}

double PlanarDynamics::kinetic_energy(const MechanismState& state) const {
  (void)robot_.inverse(state.position_m);  // InputError when unreachable
  double t = 0.5 * end_point_mass_ * state.velocity_m_s.squaredNorm();
  for (std::size_t i = 0; i < mechanism_leg_count; ++i) {
    const double speed =
        leg_motion(robot_.geometry().legs[i], state.position_m, state.velocity_m_s, robot_.singularity_tolerance()).speed;
    t += 0.5 * joint_inertia_[i] * speed * speed;
  }
  return t;
}

double PlanarDynamics::magnetic_energy(const MechanismState& state) const noexcept {
  double e = 0.0;
  for (std::size_t i = 0; i < mechanism_leg_count; ++i) {
    if (powered_[i]) e += 0.5 * motors_[i].parameters().l_p * state.current_a[i] * state.current_a[i];
  }
  return e;
}

double PlanarDynamics::stored_energy(const MechanismState& state) const {
  return kinetic_energy(state) + magnetic_energy(state);
}

InternalTorque PlanarDynamics::internal_torque(const MechanismState& state) const {
  (void)robot_.inverse(state.position_m);  // InputError when unreachable
  const Dynamics dyn = evaluate(state.position_m, state.velocity_m_s, state.current_a, 0.0);
  InternalTorque internal;
  internal.direction = dyn.direction;
  internal.torque_n_m = dyn.direction.dot(dyn.torque);
  for (std::size_t i = 0; i < mechanism_leg_count; ++i) {
    const double current = internal.torque_n_m * dyn.direction(static_cast<Eigen::Index>(i)) * current_per_torque_[i];
    internal.joule_power_w += motors_[i].parameters().r_p * current * current;
  }
  return internal;
}

Eigen::Matrix2d PlanarDynamics::mass_matrix(const Vec2& c) const {
  const Eigen::Matrix<double, 3, 2> g = robot_.joint_jacobian(c);  // InputError when unreachable
  Eigen::Matrix2d mass = end_point_mass_ * Eigen::Matrix2d::Identity();
  for (std::size_t i = 0; i < mechanism_leg_count; ++i) {
    const Vec2 gi = g.row(static_cast<Eigen::Index>(i)).transpose();
    mass += joint_inertia_[i] * gi * gi.transpose();
  }
  return mass;
}

double PlanarDynamics::effective_inertia(int leg, const Vec2& c) const {
  const Vec2 g = robot_.joint_jacobian(c).row(static_cast<Eigen::Index>(index(leg))).transpose();
  const Eigen::Matrix2d mass = mass_matrix(c);
  // g^T M^-1 g by the 2x2 adjugate: (M11 gx^2 - 2 M01 gx gy + M00 gy^2) / det M.
  const double det = mass.determinant();
  const double quadratic =
      (mass(1, 1) * g.x() * g.x() - 2.0 * mass(0, 1) * g.x() * g.y() + mass(0, 0) * g.y() * g.y()) / det;
  return 1.0 / quadratic;
}

}  // namespace fsmc
