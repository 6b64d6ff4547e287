#include "fsmc/core/laws/boundary.hpp"

#include <cmath>

#include "fsmc/core/scenario.hpp"

namespace fsmc {

void validate(const BoundaryLayerSmcGains& gains, const std::string& field) {
  validate(gains.surface, field + ".surface");
  validate_fields(gains, Law<ControllerKind::boundary>::fields, field);
}

using Boundary = Law<ControllerKind::boundary>;

std::unique_ptr<Controller> Boundary::make(const Scenario& scenario, const Gains& gains) {
  return std::make_unique<BoundaryLayerSmc>(scenario.model(), gains);
}

CLawText Boundary::c_text(const CLawWriter& w, const Gains& g) {
  return {.equation = "u = u_eq - k S - (epsilon + D/b0) sat(S/phi)   (boundary layer)",
          .state = {{"surface", "S of the last step, rad/s^2 (for telemetry)"}},
          .definitions =
              w.sliding_functions(g.surface, false) + "\n" + w.constant("K", g.k, "V/(rad/s^2)") +
              w.constant("SWITCHING", g.epsilon + g.disturbance_bound / w.model().b0, "epsilon + D/b0, V") +
              w.constant("PHI", g.phi, "rad/s^2") +
              "\n/* sat: clipped to [-1, 1] */\nstatic real sat(real v) { return v > 1 ? (real)1 : (v < -1 ? (real)-1 : v); }\n",
          .step = CLawWriter::tracking_errors() +
                  "  state->surface = sliding_surface(e);\n"
                  "  return equivalent_control(x, reference, e) - K * state->surface -\n"
                  "         SWITCHING * sat(state->surface / PHI);\n"};
}

double Boundary::term_size(const Gains& g, const TermSizeInput& in, double&) {
  return equivalent_control_size(in, g.surface) + g.k * surface_terms_size(in, g.surface) + g.epsilon +
         g.disturbance_bound / std::abs(in.model.b0);
}

}  // namespace fsmc
