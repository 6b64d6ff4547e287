#include "fsmc/core/laws/classic.hpp"

#include <cmath>

#include "fsmc/core/scenario.hpp"

namespace fsmc {

void validate(const ClassicSmcGains& gains, const std::string& field) {
  validate(gains.surface, field + ".surface");
  validate_fields(gains, Law<ControllerKind::classic>::fields, field);
}

using Classic = Law<ControllerKind::classic>;

std::unique_ptr<Controller> Classic::make(const Scenario& scenario, const Gains& gains) {
  return std::make_unique<ClassicSmc>(scenario.model(), gains);
}

CLawText Classic::c_text(const CLawWriter& w, const Gains& g) {
  return {.equation = "u = u_eq - k S - (epsilon + D/b0) sgn(S)   (classic sliding mode)",
          .state = {{"surface", "S of the last step, rad/s^2 (for telemetry)"}},
          .definitions = w.sliding_functions(g.surface, true) + "\n" + w.constant("K", g.k, "V/(rad/s^2)") +
                         w.constant("SWITCHING", g.epsilon + g.disturbance_bound / w.model().b0, "epsilon + D/b0, V"),
          .step = CLawWriter::tracking_errors() +
                  "  state->surface = sliding_surface(e);\n"
                  "  return equivalent_control(x, reference, e) - K * state->surface - SWITCHING * sgn(state->surface);\n"};
}

double Classic::term_size(const Gains& g, const TermSizeInput& in, double&) {
  return equivalent_control_size(in, g.surface) + g.k * surface_terms_size(in, g.surface) + g.epsilon +
         g.disturbance_bound / std::abs(in.model.b0);
}

}  // namespace fsmc
