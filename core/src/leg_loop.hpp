// Internal to core: what happens at one leg in every sample of the loop, shared by the robot's
// loop and the leg-alone loop so that both are the same experiment: sense (the exact state, or
// an observer's estimate from the encoder), compute the law, clip to the actuator limit, check
// for divergence, record, and hand the command to the truth through the delay line.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/simulation.hpp"

namespace fsmc::detail {

[[noreturn]] inline void report_divergence(int leg_number, double t, const Eigen::Vector3d& x, double error,
                                           double limit) {
  std::ostringstream message;
  message << (leg_number > 0 ? "leg " + std::to_string(leg_number) : std::string("the leg"))
          << " diverged at t = " << t << " s: ";
  if (!x.allFinite())
    message << "the state is no longer finite";
  else
    message << "|e| = " << std::abs(error) << " rad exceeds simulation.divergence_limit_rad = " << limit;
  throw SimulationDiverged(message.str(), t, leg_number);
}

class LegLoop {
public:
  //! Sizes the trace for n samples and the delay line; `observer_model` is the plant an observer
  //! believes when the sensing does not name one.
  LegLoop(Controller& controller, const SimulationOptions& options, const ThirdOrderPlant& observer_model,
          double sample_time_s, int leg_number, std::size_t n, LegTrace& trace)
      : controller_(&controller), options_(&options), leg_number_(leg_number), trace_(&trace),
        delayed_(static_cast<std::size_t>(std::max(0, options.delay_samples)), 0.0) {
    for (auto* series : {&trace.reference, &trace.position, &trace.velocity, &trace.error, &trace.surface, &trace.u})
      series->resize(n);
    if (options.sensing) {
      const PositionSensing& sensing = *options.sensing;
      encoder_.emplace(sensing, sensing.seed + static_cast<std::uint64_t>(leg_number));
      observer_.emplace(sensing.model.value_or(observer_model), sample_time_s, sensing);
    }
  }

  //! The run starts: the controller at rest, the observer where the motion starts.
  void start(const Eigen::Vector3d& reference_start) {
    controller_->reset();
    if (observer_) observer_->reset(reference_start);
    std::fill(delayed_.begin(), delayed_.end(), 0.0);
    next_ = 0;
  }

  //! Sample k at time t with the truth's state x: the command the truth holds over [t_k, t_k+1).
  double sample(std::size_t k, double t, const Eigen::Vector3d& x, const JointReference& r) {
    const Eigen::Vector3d measured = observer_ ? observer_->correct(encoder_->measure(x[0])) : x;
    const ControlOutput out = controller_->compute({.time_s = t, .state = measured, .reference = r});
    const double u = std::clamp(out.u, -options_->u_max_v, options_->u_max_v);
    const double e = x[0] - r.position;
    if (!std::isfinite(u) || !x.allFinite() || std::abs(e) > options_->divergence_limit_rad)
      report_divergence(leg_number_, t, x, e, options_->divergence_limit_rad);
    // The observer predicts with the command as the controller computed it: an unmodelled
    // delay is unknown to it, as on a bench.
    if (observer_) observer_->predict(u);
    double applied = u;
    if (!delayed_.empty()) {
      applied = delayed_[next_];
      delayed_[next_] = u;
      next_ = (next_ + 1) % delayed_.size();
    }
    LegTrace& trace = *trace_;
    trace.reference[k] = r.position;
    trace.position[k] = x[0];
    trace.velocity[k] = x[1];
    trace.error[k] = e;
    trace.surface[k] = out.surface;
    trace.u[k] = applied;
    return applied;
  }

private:
  Controller* controller_;
  const SimulationOptions* options_;
  int leg_number_;
  LegTrace* trace_;
  std::optional<Encoder> encoder_;
  std::optional<StateObserver> observer_;
  std::vector<double> delayed_;  // ring buffer of the commands not yet applied
  std::size_t next_ = 0;
};

}  // namespace fsmc::detail
