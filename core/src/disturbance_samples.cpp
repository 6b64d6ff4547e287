#include "fsmc/core/disturbance_samples.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/validation.hpp"
#include "prefault.hpp"

namespace fsmc {

DisturbanceSamples sample_disturbance(const Disturbance& disturbance, double sample_time_s, std::size_t samples) {
  require_positive(sample_time_s, "simulation.sample_time_s");
  const double h = sample_time_s;
  const std::size_t intervals = samples == 0 ? 0 : samples - 1;
  // continuous(j h / 2) for every j by rotating phasors, once per run, instead of a sine per term
  // per value: the same bits at every 1024th value and within Disturbance::sample_continuous's
  // drift bound between.
  std::vector<double> continuous = detail::mapped_series<double>(samples == 0 ? 0 : 2 * intervals + 1);
  disturbance.sample_continuous(0.5 * h, continuous);
  std::vector<double> level = detail::mapped_series<double>(intervals, 0.0);
  DisturbanceSamples result{.sample_time_s = h, .samples = detail::mapped_series<DisturbanceSample>(intervals)};

  for (const Disturbance::Step& step : disturbance.steps()) {
    // Where the step falls, in samples: at an instant t_k (to rounding) it is a level from sample
    // k on; strictly inside sample k it is that sample's inner step, and a level after it.
    const double position = step.time_s / h;
    const double nearest = std::round(position);
    const bool at_instant = std::abs(position - nearest) <= 1e-9 * std::max(1.0, std::abs(nearest));
    const double first_full = at_instant ? nearest : std::ceil(position);
    if (!at_instant && position > 0.0 && position < static_cast<double>(intervals)) {
      const auto k = static_cast<std::size_t>(std::floor(position));
      DisturbanceSample& inside = result.samples[k];
      if (inside.inner_size != 0.0 || std::isfinite(inside.inner_offset_s)) {
        std::ostringstream message;
        message << "disturbance: two steps fall inside the control sample at t = " << static_cast<double>(k) * h
                << " s (one at " << step.time_s << " s): a sample can split at one step only; "
                << "move a step or shorten simulation.sample_time_s";
        throw InputError(message.str());
      }
      inside.inner_offset_s = step.time_s - static_cast<double>(k) * h;
      inside.inner_size = step.amplitude;
    }
    if (first_full >= static_cast<double>(intervals)) continue;
    for (std::size_t k = first_full <= 0.0 ? 0 : static_cast<std::size_t>(first_full); k < intervals; ++k)
      level[k] += step.amplitude;
  }
  for (std::size_t k = 0; k < intervals; ++k) {
    DisturbanceSample& s = result.samples[k];
    s.start = continuous[2 * k] + level[k];
    s.mid = continuous[2 * k + 1] + level[k];
    s.end = continuous[2 * k + 2] + level[k];
  }
  return result;
}

}  // namespace fsmc
