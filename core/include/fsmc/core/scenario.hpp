// A complete, self-contained description of one study case: the robot, the motion, the servo of
// every leg, the disturbance, the sampling and the gains of every controller. `Scenario::paper()`
// is the paper's case; scenarios/paper.yaml spells out the same values for users to edit.
//
// The simulated plant and the controllers' model of it are kept apart on purpose: robustness
// studies perturb one and not the other.
#pragma once

#include <array>
#include <memory>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fsmc/core/disturbance.hpp"
#include "fsmc/core/fuzzy_rule_base.hpp"
#include "fsmc/core/kinematics.hpp"
#include "fsmc/core/law_registry.hpp"
#include "fsmc/core/mechanism_registry.hpp"
#include "fsmc/core/metrics.hpp"
#include "fsmc/core/motion.hpp"
#include "fsmc/core/planar_dynamics.hpp"
#include "fsmc/core/plant.hpp"
#include "fsmc/core/reduced_truth.hpp"
#include "fsmc/core/servo_motor.hpp"
#include "fsmc/core/simulation.hpp"
#include "fsmc/core/trajectory.hpp"
#include "fsmc/core/truth.hpp"

namespace fsmc {

//! Writes to_string(kind) (messages, logs, and test names: GoogleTest prints with it).
std::ostream& operator<<(std::ostream& os, ControllerKind kind);

//! The robot being simulated (truth.hpp), apart from what the controllers believe.
struct TruthSpec {
  TruthKind kind = TruthKind::reduced;
  //! Each axis's servo (motor and mechanism truths), one per axis; empty: the scenario's `motor`
  //! on every axis.
  std::optional<std::vector<ServoMotorParameters>> motors;
  //! What the reduced plant leaves out, one per axis (motor and mechanism truths); the default is
  //! none on each of the paper's three legs.
  std::vector<MotorExtras> extras = std::vector<MotorExtras>(3);
  //! What the reduced truth (the plant) adds on every axis: the amplifier's limit
  //! (reduced_truth.hpp); none by default.
  PlantInputExtras plant_input;
  //! The links' and the end effector's masses (mechanism truth).
  MechanismParameters mechanism;
  //! The encoder on each motor shaft, for experiments and position-only sensing: counts per
  //! motor revolution (the joint's quantum is 2 pi / (counts i)), and its noise, rad at the joint.
  double encoder_counts_per_rev = 131072.0;
  double encoder_noise_rad = 1e-6;
};

struct Scenario {
  std::string name = "paper";
  //! The mechanism's kind and parameters (mechanism_registry.hpp); the default is the paper's robot.
  MechanismSpec mechanism;
  //! What every axis follows; the default is the paper's move of the end point.
  Motion motion;
  //! The servo's parameters, the paper's by default; none for a servo known only by its plant
  //! (an identified one): its truth is then the plant plus what truth: states (reduced_truth.hpp).
  std::optional<ServoMotorParameters> motor = ServoMotorParameters{};
  //! The simulated servo of every leg; by default the reduced plant of `motor`.
  ThirdOrderPlant plant = reduced_plant(*motor);
  //! What the controllers believe the plant is; empty means they know it exactly.
  std::optional<ThirdOrderPlant> controller_model;
  //! The simulated robot; the default is the reduced plant `plant` on every leg.
  TruthSpec truth;
  Disturbance disturbance = Disturbance::paper_default();
  SimulationOptions simulation;
  ControllerGains gains;
  //! A rule base that replaces the fuzzy controller's diagonal one (`--flc FILE`): the fuzzy
  //! controller is then RuleBaseSmc (rule_base_smc.hpp). Immutable, so copies share it.
  std::shared_ptr<const fuzzy::MamdaniRuleBase> fuzzy_rule_base;

  [[nodiscard]] static Scenario paper();
  [[nodiscard]] ThirdOrderPlant model() const { return controller_model.value_or(plant); }
  //! How many servo axes the mechanism has.
  [[nodiscard]] std::size_t axes() const { return axes_of(mechanism); }
  //! The planar robot's geometry, for what only that kind has (the study's end-point analyses);
  //! InputError naming `mechanism` for another kind.
  [[nodiscard]] const RobotGeometry& geometry() const;
  [[nodiscard]] RobotGeometry& geometry();
  //! The motion as the end point's point-to-point move; InputError naming `motion` otherwise.
  [[nodiscard]] const PointToPointMotion& task_motion() const;
  [[nodiscard]] PointToPointMotion& task_motion();
  //! The servo's parameters; InputError naming `motor` for a scenario that has only its plant.
  [[nodiscard]] const ServoMotorParameters& servo() const;
  //! b0 of the nominal servo, by which the motors' truths scale d(t) into volts: the reduced
  //! plant's of `motor`, or the plant's without one.
  [[nodiscard]] double nominal_b0() const { return motor ? reduced_plant(*motor).b0 : plant.b0; }
  //! The truth's servo of every axis: truth.motors, or `motor` on each of axes().
  [[nodiscard]] std::vector<ServoMotorParameters> truth_motors() const;
  //! The encoder's quantum at the joint, rad: 2 pi / (counts per revolution x the gear ratio).
  [[nodiscard]] double encoder_quantum_rad() const;
};

//! The truth the scenario names, ready to run at its sample time. The motors' disturbance is
//! scaled by the b0 of reduced_plant(motor), the scenario's nominal servo.
[[nodiscard]] std::unique_ptr<Truth> make_truth(const Scenario& scenario);

//! Every part of the scenario; InputError names the field.
void validate(const Scenario& scenario);

//! The controller of `kind` with the scenario's gains and model (and its fuzzy_rule_base, if any,
//! for the fuzzy kind).
[[nodiscard]] std::unique_ptr<Controller> make_controller(ControllerKind kind, const Scenario& scenario);

struct RunResult {
  Trace trace;
  Metrics metrics;
};

//! References, simulation and metrics of the scenario under one controller.
[[nodiscard]] RunResult run(const Scenario& scenario, ControllerKind kind);
//! The same with the scenario's references sampled already (sample_references of its geometry,
//! motion and sample time): many runs of one motion sample it once, and every run's trace shares
//! the table instead of copying it.
[[nodiscard]] RunResult run(const Scenario& scenario, ControllerKind kind,
                            std::shared_ptr<const ReferenceTable> references);

}  // namespace fsmc
