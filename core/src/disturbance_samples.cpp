#include "fsmc/core/disturbance_samples.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc {

DisturbanceSamples sample_disturbance(const Disturbance& disturbance, double sample_time_s, std::size_t samples) {
  require_positive(sample_time_s, "simulation.sample_time_s");
  const double h = sample_time_s;
  const std::size_t intervals = samples == 0 ? 0 : samples - 1;
  DisturbanceSamples result{.sample_time_s = h};
  result.continuous.resize(samples == 0 ? 0 : 2 * intervals + 1);
  // continuous(j h / 2) for every j by rotating phasors, once per run: ~11 ns a value instead of
  // a sine per term (340 ns for the paper's 33 terms), the same bits at every 1024th value and
  // within Disturbance::sample_continuous's drift bound (~1e-13 D over a 600 s run) between.
  disturbance.sample_continuous(0.5 * h, result.continuous);
  result.level.assign(intervals, 0.0);
  result.inner_offset.assign(intervals, std::numeric_limits<double>::infinity());
  result.inner_size.assign(intervals, 0.0);

  for (const Disturbance::Step& step : disturbance.steps()) {
    // Where the step falls, in samples: at an instant t_k (to rounding) it is a level from sample
    // k on; strictly inside sample k it is that sample's inner step, and a level after it.
    const double position = step.time_s / h;
    const double nearest = std::round(position);
    const bool at_instant = std::abs(position - nearest) <= 1e-9 * std::max(1.0, std::abs(nearest));
    const double first_full = at_instant ? nearest : std::ceil(position);
    if (!at_instant && position > 0.0 && position < static_cast<double>(intervals)) {
      const auto k = static_cast<std::size_t>(std::floor(position));
      if (result.inner_size[k] != 0.0 || std::isfinite(result.inner_offset[k])) {
        std::ostringstream message;
        message << "disturbance: two steps fall inside the control sample at t = " << static_cast<double>(k) * h
                << " s (one at " << step.time_s << " s): a sample can split at one step only; "
                << "move a step or shorten simulation.sample_time_s";
        throw InputError(message.str());
      }
      result.inner_offset[k] = step.time_s - static_cast<double>(k) * h;
      result.inner_size[k] = step.amplitude;
    }
    if (first_full >= static_cast<double>(intervals)) continue;
    for (std::size_t k = first_full <= 0.0 ? 0 : static_cast<std::size_t>(first_full); k < intervals; ++k)
      result.level[k] += step.amplitude;
  }
  return result;
}

}  // namespace fsmc
