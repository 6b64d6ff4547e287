// Internal to core: what happens at one leg in every sample of the loop, shared by the robot's
// loop and the leg-alone loop so that both are the same experiment: sense (the exact state, or
// an observer's estimate from the encoder, plus a tuning case's measurement noise), compute the
// law, clip to the actuator limit, check for divergence, record, and hand the command to the
// truth through the delay line.
//
// The loop is a template over the law and over what it records. with_law() finds the concrete
// (final) law once per run, among the classes the registered laws list (law_registry.hpp's
// LawClasses), so that compute() is a direct call the compiler can inline into the loop instead
// of a virtual call per sample; any other class (a user's own, a user's rule base) runs through
// the virtual interface, with the same numbers. The record is either the trace
// (TraceRecord) or the leg's metrics accumulated sample by sample (MetricsRecord), which gives
// leg_metrics()'s numbers to the bit without writing or re-reading six series of n samples.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <tuple>
#include <sstream>
#include <string_view>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/metrics.hpp"
#include "fsmc/core/law_registry.hpp"
#include "fsmc/core/simulation.hpp"
#include "metrics_accumulator.hpp"
#include "prefault.hpp"

namespace fsmc::detail {

//! Why the loop stopped, in the order it checks: the state, the command, the error; each
//! message says the one that failed (a command that is not a number is not an error past the
//! limit, whatever |e| is then).
[[noreturn]] inline void report_divergence(std::string_view axis_name, int leg_number, double t, const Eigen::Vector3d& x,
                                           double u, double error, double limit) {
  std::ostringstream message;
  message << (leg_number > 0 ? std::string(axis_name) + " " + std::to_string(leg_number) : "the " + std::string(axis_name))
          << " diverged at t = " << t << " s: ";
  if (!x.allFinite())
    message << "the state is no longer finite";
  else if (!std::isfinite(u))
    message << "the controller's command is " << u << " (|e| = " << std::abs(error) << " rad)";
  else if (!std::isfinite(error))
    message << "the tracking error is " << error << " (the reference is not a number)";
  else
    message << "|e| = " << std::abs(error) << " rad exceeds simulation.divergence_limit_rad = " << limit;
  throw SimulationDiverged(message.str(), t, leg_number);
}

inline void require_covered(const DisturbanceSamples& disturbance, double h, std::size_t samples) {
  if (disturbance.sample_time_s != h || disturbance.intervals() + 1 < samples)
    throw InputError("simulation: the disturbance samples do not cover the reference at this sample time");
}

//! What every leg-alone run checks before its first sample (InputError).
inline void check_leg_inputs(const DiscretePlant& plant, const DisturbanceSamples& disturbance,
                             std::span<const JointReference> reference, const SimulationOptions& options) {
  validate(options);
  if (reference.empty()) throw InputError("simulation: the reference has no samples");
  require_covered(disturbance, plant.sample_time_s, reference.size());
}

template <class F>
decltype(auto) with_law_among(Controller& controller, F& f, std::tuple<>*) {
  return f(controller);
}

template <class F, class Law, class... Others>
decltype(auto) with_law_among(Controller& controller, F& f, std::tuple<Law, Others...>*) {
  if (auto* law = dynamic_cast<Law*>(&controller)) return f(*law);
  return with_law_among(controller, f, static_cast<std::tuple<Others...>*>(nullptr));
}

//! Calls f(law) with `controller` as its concrete final class when it is one of the registered
//! laws' (LawClasses), as Controller& otherwise. Once per run: a dynamic_cast per class.
template <class F>
decltype(auto) with_law(Controller& controller, F&& f) {
  return with_law_among(controller, f, static_cast<LawClasses*>(nullptr));
}

//! Records every sample into a LegTrace sized once for n samples: written by index, so that the
//! loop pays no capacity check per sample. A fresh trace's pages are mapped in one call before
//! they are zeroed (prefault.hpp), instead of one page fault per page.
class TraceRecord {
public:
  TraceRecord(LegTrace& trace, std::size_t n) : trace_(&trace) {
    for (auto* series : {&trace.reference, &trace.position, &trace.velocity, &trace.error, &trace.surface, &trace.u}) {
      reserve_mapped(*series, n);
      series->resize(n);
    }
  }
  void operator()(std::size_t k, double reference, const Eigen::Vector3d& x, double e, double surface,
                  double applied) noexcept {
    LegTrace& trace = *trace_;
    trace.reference[k] = reference;
    trace.position[k] = x[0];
    trace.velocity[k] = x[1];
    trace.error[k] = e;
    trace.surface[k] = surface;
    trace.u[k] = applied;
  }

private:
  LegTrace* trace_;
};

//! leg_metrics() of the trace the run would have written, accumulated as it runs (the same
//! accumulator leg_metrics() feeds the stored trace through), with nothing stored per sample.
class MetricsRecord {
public:
  MetricsRecord(std::size_t n, double sample_time_s, double u_max_v) : metrics_(n, sample_time_s, u_max_v) {}

  void operator()(std::size_t k, double /*reference*/, const Eigen::Vector3d& /*x*/, double e, double /*surface*/,
                  double u) noexcept {
    metrics_.add(k, e, u);
  }

  //! The metrics once every sample is recorded.
  [[nodiscard]] LegMetrics finish() const noexcept { return metrics_.finish(); }

private:
  LegMetricsAccumulator metrics_;
};

template <class Law, class Record>
class LegLoop {
public:
  //! The delay line and the sensing; `observer_model` is the plant an observer believes when the
  //! sensing does not name one. `noise`, when not empty, is added to the state the law reads at
  //! sample k (noise[min(k, size - 1)]): a tuning case's noisy sensors.
  LegLoop(Law& controller, const SimulationOptions& options, const ThirdOrderPlant& observer_model,
          double sample_time_s, int leg_number, Record record, std::span<const Eigen::Vector3d> noise = {})
      : controller_(&controller), options_(&options), leg_number_(leg_number), record_(record), noise_(noise),
        delayed_(static_cast<std::size_t>(std::max(0, options.delay_samples)), 0.0) {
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
  //! Always inlined into the loop, as the plant's step: the state would otherwise cross a call.
  [[gnu::always_inline]] double sample(std::size_t k, double t, const Eigen::Vector3d& x, const JointReference& r) {
    Eigen::Vector3d measured = observer_ ? observer_->correct(encoder_->measure(x[0])) : x;
    if (!noise_.empty()) measured += noise_[std::min(k, noise_.size() - 1)];
    const ControlOutput out = controller_->compute({.time_s = t, .state = measured, .reference = r});
    const double u = std::clamp(out.u, -options_->u_max_v, options_->u_max_v);
    const double e = x[0] - r.position;
    if (!std::isfinite(u) || !x.allFinite() || !(std::abs(e) <= options_->divergence_limit_rad))
      report_divergence(axis_name_, leg_number_, t, x, u, e, options_->divergence_limit_rad);
    // The observer predicts with the command as the controller computed it: an unmodelled
    // delay is unknown to it, as on a bench.
    if (observer_) observer_->predict(u);
    double applied = u;
    if (!delayed_.empty()) {
      applied = delayed_[next_];
      delayed_[next_] = u;
      next_ = (next_ + 1) % delayed_.size();
    }
    record_(k, r.position, x, e, out.surface, applied);
    return applied;
  }

  [[nodiscard]] const Record& record() const noexcept { return record_; }
  //! What a divergence message calls this loop's servo: "leg" (the default), or the mechanism's
  //! word for it (Mechanism::axis_name, a string with static storage).
  void set_axis_name(std::string_view name) noexcept { axis_name_ = name; }

private:
  Law* controller_;
  const SimulationOptions* options_;
  int leg_number_;
  std::string_view axis_name_ = "leg";
  Record record_;
  std::span<const Eigen::Vector3d> noise_;
  std::optional<Encoder> encoder_;
  std::optional<StateObserver> observer_;
  std::vector<double> delayed_;  // ring buffer of the commands not yet applied
  std::size_t next_ = 0;
};

}  // namespace fsmc::detail
