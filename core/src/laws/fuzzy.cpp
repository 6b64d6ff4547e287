#include "fsmc/core/laws/fuzzy.hpp"

#include "fsmc/core/fuzzy_diagonal.hpp"
#include "fsmc/core/rule_base_smc.hpp"
#include "fsmc/core/scenario.hpp"

namespace fsmc {

void validate(const FuzzySmcGains& gains, const std::string& field) {
  validate(gains.surface, field + ".surface");
  validate_fields(gains, Law<ControllerKind::fuzzy>::fields, field);
  (void)fuzzy::diagonal_term_centres(gains.spread_alpha, field + ".spread_alpha");  // the terms must stay apart
}

using Fuzzy = Law<ControllerKind::fuzzy>;

std::unique_ptr<Controller> Fuzzy::make(const Scenario& scenario, const Gains& gains) {
  if (scenario.fuzzy_rule_base) return std::make_unique<RuleBaseSmc>(scenario.model(), gains, scenario.fuzzy_rule_base);
  return std::make_unique<FuzzySmc>(scenario.model(), gains);
}

namespace {

//! The diagonal rule base's centroid in closed form, as fuzzy_diagonal.cpp computes it.
std::string diagonal_map(const CLawWriter& w, const FuzzySmcGains& g) {
  const fuzzy::DiagonalMap map(g.spread_alpha);
  std::string t = w.constant("K", g.k, "V/(rad/s^2)") + w.constant("INPUT_SCALE", g.input_scale, "1/(rad/s^2)") +
                  w.constant("OUTPUT_SCALE", g.output_scale, "V");
  t += "\n/* The diagonal rule base's centroid in closed form (fuzzysmc's fuzzy_diagonal.cpp): on the segment\n"
       " * [p, p + 1/inv_width] between neighbouring term centres that x = min(|s|, 3) falls in, two rules\n"
       " * fire and the centroid is p + M(t) / A(t), t = (x - p) inv_width, with A quadratic and M cubic. */\n";
  t += "static const real CENTRE_4 = " + w.literal(map.c4()) + ";\nstatic const real CENTRE_5 = " + w.literal(map.c5()) +
       ";\n";
  t += "static const real SEGMENT[3][9] = {  /* p, inv_width, area[0..2], moment[0..3] */\n";
  for (const auto& sg : map.segments()) {
    t += "  {" + w.literal(sg.p) + ", " + w.literal(sg.inv_width);
    for (double a : sg.area) t += ", " + w.literal(a);
    for (double mo : sg.moment) t += ", " + w.literal(mo);
    t += "},\n";
  }
  t += "};\n\n";
  t += "static real diagonal_map(real s) {\n"
       "  real x;\n  const real *g;\n  real t, area, moment, centroid;\n"
       "  if (s != s) return 0;  /* NaN: no rule fires */\n"
       "  x = s < 0 ? -s : s;\n  if (x > 3) x = 3;\n"
       "  g = SEGMENT[(x >= CENTRE_4) + (x >= CENTRE_5)];\n"
       "  t = (x - g[0]) * g[1];\n"
       "  area = g[2] + t * (g[3] + t * g[4]);\n"
       "  moment = g[5] + t * (g[6] + t * (g[7] + t * g[8]));\n"
       "  centroid = g[0] + moment / area;\n"
       "  return s > 0 ? -centroid : centroid;  /* the map is odd and opposes S */\n}\n";
  return t;
}

}  // namespace

CLawText Fuzzy::c_text(const CLawWriter& w, const Gains& g) {
  return {.equation = "u = u_eq - k S + output_scale U(input_scale S)   (fuzzy; U: the diagonal\n"
                      " *   rule base's exact centroid, in closed form)",
          .state = {{"surface", "S of the last step, rad/s^2 (for telemetry)"}},
          .definitions = w.sliding_functions(g.surface, false) + "\n" + diagonal_map(w, g),
          .step = CLawWriter::tracking_errors() +
                  "  state->surface = sliding_surface(e);\n"
                  "  return equivalent_control(x, reference, e) - K * state->surface +\n"
                  "         OUTPUT_SCALE * diagonal_map(INPUT_SCALE * state->surface);\n"};
}

double Fuzzy::term_size(const Gains& g, const TermSizeInput& in, double&) {
  return equivalent_control_size(in, g.surface) + g.k * surface_terms_size(in, g.surface) + 3.0 * g.output_scale;
}

}  // namespace fsmc
