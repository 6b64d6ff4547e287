#include "fsmc/core/laws/pid.hpp"

#include <cmath>

#include "fsmc/core/scenario.hpp"

namespace fsmc {

void validate(const PidGains& gains, const std::string& field) {
  validate_fields(gains, Law<ControllerKind::pid>::fields, field);
}

using PidLaw = Law<ControllerKind::pid>;

std::unique_ptr<Controller> PidLaw::make(const Scenario& scenario, const Gains& gains) {
  return std::make_unique<Pid>(gains, scenario.simulation.sample_time_s, scenario.simulation.u_max_v,
                               scenario.gains.classic.surface);
}

CLawText PidLaw::c_text(const CLawWriter& w, const Gains& g) {
  CLawText t{.equation = "u = -(kp e + ki I + kd e'),  I <- I + e h unless saturated   (PID)",
             .state = {{"integral", "the integral of e, rad s"}},
             .integrates = true};
  t.definitions = w.constant("KP", g.kp, "V/rad") + w.constant("KI", g.ki, "V/(rad s)") +
                  w.constant("KD", g.kd, "V s/rad") + w.constant("H", w.sample_time_s(), "s");
  if (w.has_limit()) t.definitions += w.constant("U_MAX", w.u_max_v(), "V: the integral stops while u is beyond it");
  t.step = "  const real e = x[0] - reference[0];\n  const real de = x[1] - reference[1];\n";
  t.step += "  const real u = -(KP * e + KI * state->integral + KD * de);\n";
  if (w.has_limit()) {
    t.step += "  /* conditional integration: no integrating of the error that pushes u further out */\n";
    t.step += "  const int saturated_low = u <= -U_MAX && e > 0;\n  const int saturated_high = u >= U_MAX && e < 0;\n";
    t.step += "  if (!saturated_low && !saturated_high) state->integral += e * H;\n";
  } else {
    t.step += "  state->integral += e * H;\n";
  }
  t.step += "  return u;\n";
  return t;
}

double PidLaw::term_size(const Gains& g, const TermSizeInput& in, double& integral_bound) {
  const TrackingError e = tracking_error(in.input);
  const double size = g.kp * std::abs(e.position) + integral_bound + g.kd * std::abs(e.velocity);
  integral_bound += g.ki * std::abs(e.position) * in.sample_time_s;
  return size;
}

}  // namespace fsmc
