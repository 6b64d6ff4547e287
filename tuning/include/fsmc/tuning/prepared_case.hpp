// One tuning case made ready for thousands of evaluations: everything that does not depend on the
// gains is computed once (the robot, the joint references of every leg, the exact ZOH plant, the
// disturbance at every half sample, the measurement noise of every leg), so that an evaluation
// only builds a controller and runs core's sampled loop (fsmc::simulate_leg on the shared
// DisturbanceSamples, so that no evaluation re-evaluates the many-term d(t) at every step).
//
// With measurement noise the controller reads the state plus the leg's noise sample of that time
// on (y, y', y'') (core's simulate_leg with noise); the plant, the metrics and the divergence
// test see the true state. Without noise the trace is exactly that of fsmc::simulate_leg, so tuned
// costs are what `fuzzysmc simulate` reports. The loop allocates nothing once the trace has its size.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "fsmc/core/leg_metrics_run.hpp"
#include "fsmc/core/scenario.hpp"
#include "fsmc/tuning/cases.hpp"

namespace fsmc::tuning {

class PreparedCase {
public:
  //! Validates the scenario (as fsmc::validate) and the noise; InputError names the case.
  //! `sibling`, when it runs the same geometry, motion and sample time (a robust set's cases
  //! all do), lends its references instead of sampling them again (the inverse kinematics at
  //! every sample of every leg).
  explicit PreparedCase(TuningCase tuning_case, const PreparedCase* sibling = nullptr);

  [[nodiscard]] const TuningCase& tuning_case() const noexcept { return case_; }
  [[nodiscard]] const std::string& name() const noexcept { return case_.name; }
  [[nodiscard]] const Scenario& scenario() const noexcept { return case_.scenario; }
  [[nodiscard]] const Mechanism& mechanism() const noexcept { return *mechanism_; }
  //! The mechanism's servo axes (legs): every per-leg index below is 0..axes() - 1.
  [[nodiscard]] std::size_t axes() const noexcept { return mechanism_->axes(); }
  [[nodiscard]] const ReferenceTable& references() const noexcept { return references_; }
  [[nodiscard]] const DiscretePlant& plant() const noexcept { return plant_; }
  //! Samples per leg, n + 1.
  [[nodiscard]] std::size_t samples() const noexcept { return references_.time_s.size(); }

  //! The controller of `kind` with `gains` and the case's model (Scenario::model()).
  [[nodiscard]] std::unique_ptr<Controller> make_controller(ControllerKind kind, const ControllerGains& gains) const;

  //! Runs leg `leg` (0-based) under `controller` (reset first). Throws SimulationDiverged naming
  //! the leg (1-based) and the time, as simulate_leg does.
  void simulate_leg(int leg, Controller& controller, LegTrace& trace) const;
  //! leg_metrics() of that run, to the bit, accumulated as it runs (no trace): the joint-space
  //! evaluation. Throws as simulate_leg does.
  [[nodiscard]] LegMetrics leg_metrics(int leg, Controller& controller) const;
  //! Leg `leg` (0-based) under `controller` as one leg of a batch for simulate_legs_metrics, which
  //! runs it as leg_metrics(leg, controller) does. It points into this case: keep the case alive.
  [[nodiscard]] LegRun leg_run(int leg, Controller& controller) const;

  //! |C - C_d| in mm at every sample, C the mechanism's end point of the legs' positions
  //! (Mechanism::end_point_of), as simulate_robot and compute_metrics find it. `out` is resized
  //! once. Only for a mechanism with an end point.
  void task_error_mm(std::span<const LegTrace> legs, std::vector<double>& out) const;

  //! The disturbance at every half sample, shared by the legs and by every evaluation.
  [[nodiscard]] const DisturbanceSamples& disturbance() const noexcept { return disturbance_; }
  //! Leg `leg`'s noise on (y, y', y'') at every sample; empty without noise.
  [[nodiscard]] const std::vector<Eigen::Vector3d>& noise(int leg) const;

private:
  TuningCase case_;
  std::shared_ptr<const Mechanism> mechanism_;
  ReferenceTable references_;
  DiscretePlant plant_;
  DisturbanceSamples disturbance_;
  std::vector<std::vector<Eigen::Vector3d>> noise_;  // one per leg, each empty without noise
};

}  // namespace fsmc::tuning
