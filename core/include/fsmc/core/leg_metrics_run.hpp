// One leg alone, judged as it runs: the leg_metrics() of the trace simulate_leg would write,
// to the bit, accumulated sample by sample instead (nothing stored per sample, no second pass
// over six series of n samples). The tuner's inner loop, where only the metrics are kept.
#pragma once

#include <Eigen/Core>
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

}  // namespace fsmc
