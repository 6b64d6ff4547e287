// One leg alone, judged as it runs: the leg_metrics() of the trace simulate_leg would write,
// to the bit, accumulated sample by sample instead (nothing stored per sample, no second pass
// over six series of n samples). The tuner's inner loop, where only the metrics are kept.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>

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

//! What one of three legs run together needs of its own: its law, reference and noise.
struct LegOfThree {
  Controller* controller = nullptr;
  std::span<const JointReference> reference;  //!< the same number of samples for the three
  std::span<const Eigen::Vector3d> noise;     //!< empty: exact sensing
  int leg_number = 0;
};

//! Three legs of one plant, disturbance and options (a tuning case's legs) run together, sample
//! by sample: three independent chains the processor overlaps, where one leg alone waits on its
//! own law -> command -> plant chain. Each leg's metrics are simulate_leg_metrics' to the bit.
//! A divergence throws the first one in time (legs in order within a sample), which is the
//! earliest of the three runs alone; the other legs' metrics are then not computed. The laws
//! must be of one class (clones of one law) to be called directly; otherwise through the vtable.
[[nodiscard]] std::array<LegMetrics, 3> simulate_three_legs_metrics(const DiscretePlant& plant,
                                                                   const DisturbanceSamples& disturbance,
                                                                   const std::array<LegOfThree, 3>& legs,
                                                                   const SimulationOptions& options);

}  // namespace fsmc
