// One leg alone, judged as it runs: the leg_metrics() of the trace simulate_leg would write,
// to the bit, accumulated sample by sample instead (nothing stored per sample, no second pass
// over six series of n samples). The tuner's inner loop, where only the metrics are kept.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <string>

#include "fsmc/core/metrics.hpp"
#include "fsmc/core/simulation.hpp"

namespace fsmc {

//! simulate_leg(plant, disturbance, controller, reference, options, leg_number, trace, noise)
//! followed by leg_metrics(trace, plant.sample_time_s, options.u_max_v), without the trace.
//! Throws as simulate_leg does. Allocation-free unless options.delay_samples > 0 or sensing is set
//! (the delay line and the observer, once per run).
[[nodiscard]] LegMetrics simulate_leg_metrics(const DiscretePlant& plant, const DisturbanceSamples& disturbance,
                                              Controller& controller, std::span<const JointReference> reference,
                                              const SimulationOptions& options, int leg_number,
                                              std::span<const Eigen::Vector3d> noise = {});

//! One leg of a batch for simulate_legs_metrics: everything it runs on is its own, so that legs
//! of different cases (a robust set's) share a batch.
struct LegRun {
  const DiscretePlant* plant = nullptr;
  const DisturbanceSamples* disturbance = nullptr;
  const SimulationOptions* options = nullptr;
  Controller* controller = nullptr;
  std::span<const JointReference> reference;
  std::span<const Eigen::Vector3d> noise;  //!< empty: exact sensing
  int leg_number = 0;
};

//! How one leg of a batch ended: its metrics, or what simulate_leg_metrics would have thrown.
struct LegRunOutcome {
  LegMetrics metrics;         //!< when !failed
  bool failed = false;
  bool diverged = false;      //!< failed by SimulationDiverged; otherwise its inputs were refused
  double failed_at_s = 0.0;   //!< SimulationDiverged::time_s(); 0 for refused inputs
  std::string message;        //!< what() of the exception
};

//! simulate_leg_metrics for every leg, outcomes[i] for legs[i] (outcomes.size() == legs.size()):
//! each leg's metrics, or its divergence, are those of the leg run alone, to the bit, and a leg
//! that fails stops alone. Neighbouring legs with the same number of samples and laws of one
//! class run interleaved, up to four at a time, sample by sample: independent chains the
//! processor overlaps, where one leg alone waits on its own law -> command -> plant chain. The
//! law is then called directly; laws of different classes go through the vtable.
void simulate_legs_metrics(std::span<const LegRun> legs, std::span<LegRunOutcome> outcomes);

}  // namespace fsmc
