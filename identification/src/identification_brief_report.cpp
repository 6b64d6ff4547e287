// IdentificationResult's own words: the report `fuzzysmc identify` prints.
#include <sstream>

#include "identification_report.hpp"

namespace fsmc::identification {

std::string IdentificationResult::structure_name() const {
  std::string s;
  switch (model.order) {
    case ModelOrder::first: s = "integrator + first order K/(s(tau s + 1)) = b0/(s^2 + a1 s)"; break;
    case ModelOrder::second: s = "second order b0/(s^2 + a1 s + a0)"; break;
    case ModelOrder::third: s = "third order y''' + a2 y'' + a1 y' + a0 y = b0 u"; break;
  }
  if (options.estimate_input_offset) s += ", input offset";
  if (options.estimate_dead_zone) s += ", dead zone";
  if (options.estimate_delay) s += ", delay";
  return s;
}

std::string IdentificationResult::brief_report() const {
  using detail::percent;
  std::ostringstream out;
  const bool speed = options.output == OutputKind::speed;
  out << (model.order == ModelOrder::third ? "third-order plant y''' + a2 y'' + a1 y' + a0 y = b0 u"
                                           : structure_name())
      << " from " << samples() << " samples at " << printf_string("%.6g", 1.0 / sample_time_s) << " Hz"
      << (uniformly_sampled ? "" : printf_string(" (mean; irregular: %zu distinct intervals)", distinct_intervals));
  if (options.estimate_delay || model.delay_s > 0.0)
    out << printf_string(", input delay %.4g ms (%.3g samples)", 1e3 * model.delay_s, model.delay_s / sample_time_s);
  out << "\n";
  if (speed) out << "  y is the speed (rad/s): the model is the angle's, y = d/dt of its output\n";
  for (const CoefficientEstimate& c : coefficients) {
    if (!c.estimated) {
      if (c.name == "a2" && model.order != ModelOrder::third) continue;  // not in the model
      out << printf_string("  %-4s = %-14.9g (fixed)\n", c.name.c_str(), c.value);
      continue;
    }
    out << printf_string("  %-4s = %-14.9g +- %-11.4g (%s)\n", c.name.c_str(), c.value, c.standard_error,
                         percent(c.relative_standard_error()).c_str());
  }
  if (options.estimate_input_offset)
    out << printf_string("  input offset = %.6g +- %.3g V\n", model.input_offset_v, input_offset_standard_error);
  if (options.estimate_dead_zone)
    out << printf_string("  dead zone = +-%.6g +- %.3g V\n", model.dead_zone_v, dead_zone_standard_error);
  for (const DerivedQuantity& d : combinations)
    out << printf_string("  %s %s = %.9g +- %.4g %s (%s)\n", d.name.c_str(), d.formula.c_str(), d.value,
                         d.standard_error, d.unit.c_str(),
                         percent(d.value != 0.0 ? d.standard_error / std::abs(d.value) : 0.0).c_str());
  if (options.estimate_initial_state)
    out << printf_string("  initial state: estimated, x(0) = (%.6g, %.6g, %.6g) +- (%.3g, %.3g, %.3g) (rad, rad/s, "
                         "rad/s^2)\n",
                         initial_state(0), initial_state(1), initial_state(2), initial_state_standard_errors(0),
                         initial_state_standard_errors(1), initial_state_standard_errors(2));
  else
    out << "  initial state: at rest, u = 0 before the first sample (assumed; --initial-state estimates it)\n";
  out << "  poles (rad/s):";
  for (const auto& p : model.poles()) out << " " << detail::pole_text(p) << ";";
  if (const double lift_pole = lift_pole_rad_s(); lift_pole > 0.0)
    out << printf_string(" (lifted to third order by a pole at %.4g rad/s)", lift_pole);
  out << "\n  " << identifiability << "\n";
  const char* unit = speed ? "rad/s" : "rad";
  out << printf_string("  fit %.4f %%, residual rms %.4g %s, noise %.4g %s", fit_percent, residual_rms_rad, unit,
                       noise_std_rad, unit);
  if (!noise_model.ar_coefficients.empty())
    out << printf_string(" (standard errors for AR(%zu) residuals)", noise_model.ar_coefficients.size());
  out << printf_string("; AIC %.6g, BIC %.6g (%zu parameters)\n", aic, bic, estimated_parameters);
  if (residual_tests.samples > 0) {
    const CorrelationTest& x = residual_tests.independence;
    out << printf_string("  residual tests (99 %%): whiteness Q = %.4g / %.4g %s, independence from past inputs ",
                         residual_tests.whiteness.statistic, residual_tests.whiteness.threshold,
                         residual_tests.whiteness.passed() ? "passed" : "FAILED")
        << (x.applicable ? printf_string("Q = %.4g / %.4g %s", x.statistic, x.threshold, x.passed() ? "passed" : "FAILED")
                         : std::string("not applicable (the input is constant)"))
        << "\n";
  }
  out << "  solver: " << termination_text(termination, budget()) << " after " << iterations << " iterations in " << fits
      << (fits == 1 ? " fit" : " fits") << printf_string(", %.3g ms", 1e3 * time_s) << ": " << message << "\n"
      << "  start: " << start.method << "\n";
  for (const std::string& w : warnings) out << "warning: " << w << "\n";
  return out.str();
}

}  // namespace fsmc::identification
