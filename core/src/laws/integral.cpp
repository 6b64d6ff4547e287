#include "fsmc/core/laws/integral.hpp"

#include <cmath>

#include "fsmc/core/scenario.hpp"

namespace fsmc {

void validate(const IntegralSmcGains& gains, const std::string& field) {
  validate(gains.surface, field + ".surface");
  validate_fields(gains, Law<ControllerKind::integral>::fields, field);
}

using Integral = Law<ControllerKind::integral>;

std::unique_ptr<Controller> Integral::make(const Scenario& scenario, const Gains& gains) {
  return std::make_unique<IntegralSmc>(scenario.model(), gains, scenario.simulation.sample_time_s,
                                       scenario.simulation.u_max_v);
}

CLawText Integral::c_text(const CLawWriter& w, const Gains& g) {
  CLawText t{.equation = "u = u_eq - ci e / b0 - k S_I - (epsilon + D/b0) sat(S_I/phi),  S_I = S + ci I,\n"
                         " *   I <- I + e h unless saturated   (integral sliding mode)",
             .state = {{"surface", "S_I of the last step, rad/s^2 (for telemetry)"},
                       {"integral", "I, the integral of e, rad s"}},
             .integrates = true};
  t.definitions = w.sliding_functions(g.surface, false) + "\n" + w.constant("CI", g.ci, "1/s^3") +
                  w.constant("K", g.k, "V/(rad/s^2)") +
                  w.constant("SWITCHING", g.epsilon + g.disturbance_bound / w.model().b0, "epsilon + D/b0, V") +
                  w.constant("PHI", g.phi, "rad/s^2") + w.constant("H", w.sample_time_s(), "s");
  if (w.has_limit()) t.definitions += w.constant("U_MAX", w.u_max_v(), "V: the integral stops while u is beyond it");
  t.definitions +=
      "\n/* sat: clipped to [-1, 1] */\nstatic real sat(real v) { return v > 1 ? (real)1 : (v < -1 ? (real)-1 : v); }\n";
  t.step = CLawWriter::tracking_errors() + "  real s, u;\n  s = sliding_surface(e) + CI * state->integral;\n" +
           "  state->surface = s;\n" +
           "  u = equivalent_control(x, reference, e) - CI * e[0] / B0 - K * s - SWITCHING * sat(s / PHI);\n";
  if (w.has_limit()) {
    t.step += "  /* conditional integration: no integrating of the error that pushes u further out */\n";
    t.step += "  if (!(u <= -U_MAX && e[0] > 0) && !(u >= U_MAX && e[0] < 0)) state->integral += e[0] * H;\n";
  } else {
    t.step += "  state->integral += e[0] * H;\n";
  }
  t.step += "  return u;\n";
  return t;
}

double Integral::term_size(const Gains& g, const TermSizeInput& in, double& integral_bound) {
  const TrackingError e = tracking_error(in.input);
  const double b0 = std::abs(in.model.b0);
  const double surface_size = surface_terms_size(in, g.surface) + g.ci * integral_bound;
  // sat(S_I / phi) carries S_I's rounding, scaled by SWITCHING / phi, into u.
  const double switching = g.epsilon + g.disturbance_bound / b0;
  const double size = equivalent_control_size(in, g.surface) + g.ci * std::abs(e.position) / b0 +
                      (g.k + switching / g.phi) * surface_size + switching;
  integral_bound += std::abs(e.position) * in.sample_time_s;
  return size;
}

}  // namespace fsmc
