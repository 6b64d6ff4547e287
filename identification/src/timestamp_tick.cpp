#include "timestamp_tick.hpp"

#include <cmath>

#include "fsmc/core/printf_string.hpp"

namespace fsmc::identification::detail {

double timestamp_tick_s(std::span<const double> t, double mean_step_s) {
  for (const double tick : {1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9}) {
    if (!(tick < mean_step_s)) continue;
    bool whole = true;
    for (const double time : t) {
      const double ticks = time / tick;
      // A stamp read as a decimal in seconds is a multiple to within its rounding (a few ulps of t).
      if (std::abs(ticks - std::round(ticks)) > 1e-6 + 1e-15 * std::abs(time) / tick) {
        whole = false;
        break;
      }
    }
    if (whole) return tick;
  }
  return 0.0;
}

std::string timestamp_lag_warning(const SampledRecord& data, const IdentificationResult& result, Fitter& fitter,
                                  const Fit& fit) {
  const IdentificationOptions& o = result.options;
  if (result.uniformly_sampled || o.estimate_delay || o.delay_s || o.delay_samples != 0 || !result.converged())
    return {};
  const double tick = timestamp_tick_s(data.t, data.sample_time_s());
  if (!(tick > 0.0)) return {};
  const Fit lagged = fitter.solve(fit.delay_s + 0.5 * tick, fit.p);
  ServoModel model;
  Eigen::Vector3d x0;
  fitter.map().to_servo_model(lagged.p, model, x0);
  const ThirdOrderPlant moved = model.third_order_plant(result.lift_pole_rad_s());
  const double values[] = {moved.a0, moved.a1, moved.a2, moved.b0};
  std::string shifts;
  bool material = false;
  for (std::size_t i = 0; i < result.coefficients.size(); ++i) {
    const CoefficientEstimate& c = result.coefficients[i];
    if (!c.estimated || !(c.standard_error > 0.0) || !std::isfinite(c.standard_error)) continue;
    const double shift = values[i] - c.value;
    material = material || std::abs(shift) > c.standard_error;
    shifts += printf_string("%s%s by %+.3g (%.2g of its standard errors)", shifts.empty() ? "" : ", ", c.name.c_str(),
                            shift, std::abs(shift) / c.standard_error);
  }
  if (!material) return {};
  return printf_string("The times are stamped to %.3g s. A logger that stamps each event at its next tick lags it by "
                       "half a tick on average, a delay the record cannot tell from the coefficients: it moves ",
                       tick) +
         shifts + printf_string(". The standard errors do not cover it; if the stamps lag so, --delay-ms %.3g takes it "
                                "out (the half tick), and a stamp at the last tick leads by as much.",
                                0.5e3 * tick);
}

}  // namespace fsmc::identification::detail
