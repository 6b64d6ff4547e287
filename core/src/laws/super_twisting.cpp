#include "fsmc/core/laws/super_twisting.hpp"

#include <algorithm>
#include <cmath>

#include "fsmc/core/scenario.hpp"

namespace fsmc {

void validate(const SuperTwistingSmcGains& gains, const std::string& field) {
  validate(gains.surface, field + ".surface");
  validate_fields(gains, Law<ControllerKind::super_twisting>::fields, field);
}

using SuperTwisting = Law<ControllerKind::super_twisting>;

std::unique_ptr<Controller> SuperTwisting::make(const Scenario& scenario, const Gains& gains) {
  return std::make_unique<SuperTwistingSmc>(scenario.model(), gains, scenario.simulation.sample_time_s,
                                            scenario.simulation.u_max_v);
}

CLawText SuperTwisting::c_text(const CLawWriter& w, const Gains& g) {
  CLawText t{.equation = "u = u_eq - k1 |S|^(1/2) sgn(S) + v,  v <- v - k2 sgn(S) h   (super-twisting)",
             .state = {{"surface", "S of the last step, rad/s^2 (for telemetry)"}, {"integral", "v, V"}},
             .integrates = true,
             .needs_sqrt = true};
  t.definitions = w.sliding_functions(g.surface, true) + "\n" + w.constant("K1", g.k1, "V/(rad/s^2)^(1/2)") +
                  w.constant("K2", g.k2, "V/s") + w.constant("H", w.sample_time_s(), "s");
  if (w.has_limit()) t.definitions += w.constant("U_MAX", w.u_max_v(), "V: v is kept within +-U_MAX (anti-windup)");
  const std::string sqrt_fn = w.single() ? "sqrtf" : "sqrt";
  t.step = CLawWriter::tracking_errors() + "  real s, u, v;\n  s = sliding_surface(e);\n  state->surface = s;\n";
  t.step += "  u = equivalent_control(x, reference, e) - K1 * " + sqrt_fn + "(s < 0 ? -s : s) * sgn(s) + state->integral;\n";
  t.step += "  /* v' = -k2 sgn(S), held over the coming sample like the command */\n";
  t.step += "  v = state->integral - K2 * sgn(s) * H;\n";
  if (w.has_limit()) t.step += "  if (v < -U_MAX) v = -U_MAX;\n  else if (U_MAX < v) v = U_MAX;\n";
  t.step += "  state->integral = v;\n  return u;\n";
  return t;
}

double SuperTwisting::term_size(const Gains& g, const TermSizeInput& in, double& integral_bound) {
  const double size =
      equivalent_control_size(in, g.surface) + g.k1 * std::sqrt(surface_terms_size(in, g.surface)) + integral_bound;
  integral_bound = std::min(integral_bound + g.k2 * in.sample_time_s, in.u_max_v);
  return size;
}

}  // namespace fsmc
