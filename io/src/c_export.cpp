// The C99 export of a controller (c_export.hpp). Each law is written from its equation, with the
// operations in the order the C++ law does them, so that the double version agrees with it to a
// few units of rounding; the constants are the C++ controller's own numbers in the shortest text
// that reads back to the same value (double), or rounded once to float.
#include "fsmc/io/c_export.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <random>
#include <sstream>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/core/fuzzy_diagonal.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc::io {

namespace {

constexpr std::size_t run_length = 16;  // steps from init in one run of the vectors

void check_c_identifier(const std::string& name) {
  // A leading '_' would make NAME_real and the rest identifiers C reserves for itself.
  const bool ok = !name.empty() && name.size() <= 40 &&
                  std::isdigit(static_cast<unsigned char>(name[0])) == 0 && name[0] != '_' &&
                  std::all_of(name.begin(), name.end(), [](char c) {
                    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
                  });
  if (!ok)
    throw InputError("--name: expected a C identifier (letters, digits and '_', starting with a letter, "
                     "at most 40 characters), got '" + name + "'");
}

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

//! A C floating literal of `value` in the chosen precision: "0.25", "3.0", "1e+06"; "0.1f" in float.
class Literal {
public:
  explicit Literal(CPrecision p) : single_(p == CPrecision::single_precision) {}
  [[nodiscard]] std::string operator()(double value) const {
    char buffer[40];
    const auto result = single_ ? std::to_chars(buffer, buffer + sizeof buffer, static_cast<float>(value))
                                : std::to_chars(buffer, buffer + sizeof buffer, value);
    std::string text(buffer, result.ptr);
    if (text.find_first_of(".e") == std::string::npos) text += ".0";
    return single_ ? text + "f" : text;
  }

private:
  bool single_;
};

struct Emitter {
  const CControllerSpec& spec;
  Literal lit;
  std::string real;  // the typedef's name, NAME_real

  [[nodiscard]] bool single() const { return spec.precision == CPrecision::single_precision; }
  [[nodiscard]] bool has_limit() const { return std::isfinite(spec.u_max_v); }
  [[nodiscard]] bool sliding() const { return spec.kind != ControllerKind::pid; }
  [[nodiscard]] bool integrating() const {
    return spec.kind == ControllerKind::super_twisting || spec.kind == ControllerKind::pid;
  }
  [[nodiscard]] const SlidingSurface& surface() const {
    const ControllerGains& g = spec.gains;
    switch (spec.kind) {
      case ControllerKind::classic: return g.classic.surface;
      case ControllerKind::boundary: return g.boundary.surface;
      case ControllerKind::fuzzy: return g.fuzzy.surface;
      case ControllerKind::super_twisting: return g.super_twisting.surface;
      case ControllerKind::pid: break;
    }
    return g.classic.surface;  // not used by the PID law
  }

  [[nodiscard]] std::string constant(const char* name, double value, const char* comment) const {
    return "static const real " + std::string(name) + " = " + lit(value) + ";  /* " + comment + " */\n";
  }

  //! The gains of the law, one "name = value unit" a line, for the header comment.
  [[nodiscard]] std::string gains_lines() const {
    const ControllerGains& g = spec.gains;
    const auto line = [](const std::string& key, double v, const std::string& unit) {
      return " *   " + key + " = " + format_number(v) + (unit.empty() ? "" : " " + unit) + "\n";
    };
    std::string t;
    if (sliding()) t += line("c0", surface().c0, "1/s^2") + line("c1", surface().c1, "1/s");
    switch (spec.kind) {
      case ControllerKind::classic:
        t += line("k", g.classic.k, "V/(rad/s^2)") + line("epsilon", g.classic.epsilon, "V") +
             line("disturbance_bound", g.classic.disturbance_bound, "rad/s^3");
        break;
      case ControllerKind::boundary:
        t += line("k", g.boundary.k, "V/(rad/s^2)") + line("epsilon", g.boundary.epsilon, "V") +
             line("disturbance_bound", g.boundary.disturbance_bound, "rad/s^3") + line("phi", g.boundary.phi, "rad/s^2");
        break;
      case ControllerKind::fuzzy:
        t += line("k", g.fuzzy.k, "V/(rad/s^2)") + line("input_scale", g.fuzzy.input_scale, "1/(rad/s^2)") +
             line("output_scale", g.fuzzy.output_scale, "V") + line("spread_alpha", g.fuzzy.spread_alpha, "");
        break;
      case ControllerKind::super_twisting:
        t += line("k1", g.super_twisting.k1, "V/(rad/s^2)^(1/2)") + line("k2", g.super_twisting.k2, "V/s");
        break;
      case ControllerKind::pid:
        t += line("kp", g.pid.kp, "V/rad") + line("ki", g.pid.ki, "V/(rad s)") + line("kd", g.pid.kd, "V s/rad");
        break;
    }
    return t;
  }

  [[nodiscard]] std::string law_equation() const {
    switch (spec.kind) {
      case ControllerKind::classic: return "u = u_eq - k S - (epsilon + D/b0) sgn(S)   (classic sliding mode)";
      case ControllerKind::boundary: return "u = u_eq - k S - (epsilon + D/b0) sat(S/phi)   (boundary layer)";
      case ControllerKind::fuzzy:
        return "u = u_eq - k S + output_scale U(input_scale S)   (fuzzy; U: the diagonal\n"
               " *   rule base's exact centroid, in closed form)";
      case ControllerKind::super_twisting:
        return "u = u_eq - k1 |S|^(1/2) sgn(S) + v,  v <- v - k2 sgn(S) h   (super-twisting)";
      case ControllerKind::pid: return "u = -(kp e + ki I + kd e'),  I <- I + e h unless saturated   (PID)";
    }
    return "";
  }

  [[nodiscard]] std::string header() const {
    const std::string n = spec.name;
    const std::string N = upper(n);
    std::ostringstream h;
    h << "/* " << n << ".h: the " << to_string(spec.kind) << " controller as C99.\n *\n";
    std::istringstream prov(spec.provenance);
    for (std::string l; std::getline(prov, l);) h << " * " << l << "\n";
    h << " *\n * Law: " << law_equation() << "\n";
    if (sliding())
      h << " *   S = e'' + c1 e' + c0 e,  e = y - y_d;\n"
           " *   u_eq = (y_d''' + a2 y'' + a1 y' + a0 y - c1 e'' - c0 e') / b0\n";
    h << " * Gains:\n" << gains_lines();
    const ThirdOrderPlant& m = spec.model;
    h << " * Model it was designed on: y''' + a2 y'' + a1 y' + a0 y = b0 u + d with\n"
      << " *   a0 = " << format_number(m.a0) << " 1/s^3, a1 = " << format_number(m.a1) << " 1/s^2, a2 = "
      << format_number(m.a2) << " 1/s, b0 = " << format_number(m.b0) << " rad/(s^3 V)"
      << (sliding() ? "" : " (the PID law does not use it)") << "\n";
    h << " * Sample time: h = " << format_number(spec.sample_time_s) << " s (" << format_number(1.0 / spec.sample_time_s)
      << " Hz)" << (integrating() ? "; the integrator assumes exactly this period" : "") << ".\n";
    h << " * Actuator limit: " << (has_limit() ? format_number(spec.u_max_v) + " V" : "none")
      << (integrating() && has_limit() ? " (the integrator's anti-windup uses it)" : "") << ".\n";
    h << " * Arithmetic: " << (single() ? "float" : "double") << "."
      << (spec.kind == ControllerKind::super_twisting ? " Needs libm: sqrt" + std::string(single() ? "f" : "") + " (link -lm)."
                                                       : " Needs no libm.")
      << "\n *\n"
      << " * Call " << n << "_init() once, then " << n << "_step() every h seconds (e.g. from a timer\n"
      << " * interrupt) with the measured x = {y, y', y''} (rad, rad/s, rad/s^2) and the reference\n"
      << " * r = {y_d, y_d', y_d'', y_d'''} (rad ... rad/s^3). It returns u in V before the actuator limit,\n"
      << " * as fuzzysmc's controller does: clamp it to the limit before applying it. No allocation, no I/O,\n"
      << " * no global state: one " << n << "_state per axis.\n */\n";
    h << "#ifndef " << N << "_H\n#define " << N << "_H\n\n";
    h << "typedef " << (single() ? "float" : "double") << " " << real << ";\n\n";
    h << "#define " << N << "_FSMC_VERSION \"" << spec.version << "\"\n";
    h << "#define " << N << "_SAMPLE_TIME_S " << lit(spec.sample_time_s) << "\n";
    if (has_limit()) h << "#define " << N << "_U_MAX_V " << lit(spec.u_max_v) << "\n";
    h << "\ntypedef struct {\n";
    if (sliding()) h << "  " << real << " surface;   /* S of the last step, rad/s^2 (for telemetry) */\n";
    if (spec.kind == ControllerKind::super_twisting) h << "  " << real << " integral;  /* v, V */\n";
    if (spec.kind == ControllerKind::pid) h << "  " << real << " integral;  /* the integral of e, rad s */\n";
    h << "} " << n << "_state;\n\n";
    h << "void " << n << "_init(" << n << "_state *state);\n";
    h << real << " " << n << "_step(" << n << "_state *state, const " << real << " x[3], const " << real
      << " reference[4]);\n\n#endif\n";
    return h.str();
  }

  [[nodiscard]] std::string common_functions(bool with_sgn) const {
    std::string t;
    const SlidingSurface& s = surface();
    const ThirdOrderPlant& m = spec.model;
    t += constant("C0", s.c0, "1/s^2") + constant("C1", s.c1, "1/s");
    t += constant("A0", m.a0, "1/s^3") + constant("A1", m.a1, "1/s^2") + constant("A2", m.a2, "1/s") +
         constant("B0", m.b0, "rad/(s^3 V)");
    if (with_sgn)
      t += "\n/* sgn with sgn(0) = 0 */\nstatic real sgn(real v) { return v > 0 ? (real)1 : (v < 0 ? (real)-1 : (real)0); }\n";
    t += "\n/* S = e'' + c1 e' + c0 e */\nstatic real sliding_surface(const real e[3]) { return e[2] + C1 * e[1] + C0 * e[0]; }\n";
    t += "\n/* The equivalent control of the model: what cancels its own dynamics. */\n"
         "static real equivalent_control(const real x[3], const real r[4], const real e[3]) {\n"
         "  return (r[3] + A2 * x[2] + A1 * x[1] + A0 * x[0] - C1 * e[2] - C0 * e[1]) / B0;\n}\n";
    return t;
  }

  [[nodiscard]] std::string fuzzy_map() const {
    const FuzzySmcGains& g = spec.gains.fuzzy;
    const fuzzy::DiagonalMap map(g.spread_alpha);
    std::string t = constant("K", g.k, "V/(rad/s^2)") + constant("INPUT_SCALE", g.input_scale, "1/(rad/s^2)") +
                    constant("OUTPUT_SCALE", g.output_scale, "V");
    t += "\n/* The diagonal rule base's centroid in closed form (fuzzysmc's fuzzy_diagonal.cpp): on the segment\n"
         " * [p, p + 1/inv_width] between neighbouring term centres that x = min(|s|, 3) falls in, two rules\n"
         " * fire and the centroid is p + M(t) / A(t), t = (x - p) inv_width, with A quadratic and M cubic. */\n";
    t += "static const real CENTRE_4 = " + lit(map.c4()) + ";\nstatic const real CENTRE_5 = " + lit(map.c5()) + ";\n";
    t += "static const real SEGMENT[3][9] = {  /* p, inv_width, area[0..2], moment[0..3] */\n";
    for (const auto& sg : map.segments()) {
      t += "  {" + lit(sg.p) + ", " + lit(sg.inv_width);
      for (double a : sg.area) t += ", " + lit(a);
      for (double mo : sg.moment) t += ", " + lit(mo);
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

  [[nodiscard]] std::string law() const {
    const ControllerGains& g = spec.gains;
    const std::string n = spec.name;
    const std::string errors = "  real e[3];\n  e[0] = x[0] - reference[0];\n  e[1] = x[1] - reference[1];\n"
                               "  e[2] = x[2] - reference[2];\n";
    const std::string init_head = "void " + n + "_init(" + n + "_state *state) {\n";
    const std::string step_head =
        "real " + n + "_step(" + n + "_state *state, const real x[3], const real reference[4]) {\n";
    std::string t;
    switch (spec.kind) {
      case ControllerKind::classic:
      case ControllerKind::boundary: {
        const bool classic = spec.kind == ControllerKind::classic;
        const double k = classic ? g.classic.k : g.boundary.k;
        const double eps = classic ? g.classic.epsilon : g.boundary.epsilon;
        const double d = classic ? g.classic.disturbance_bound : g.boundary.disturbance_bound;
        t += common_functions(classic) + "\n" + constant("K", k, "V/(rad/s^2)") +
             constant("SWITCHING", eps + d / spec.model.b0, "epsilon + D/b0, V");
        if (!classic) {
          t += constant("PHI", g.boundary.phi, "rad/s^2");
          t += "\n/* sat: clipped to [-1, 1] */\nstatic real sat(real v) { return v > 1 ? (real)1 : (v < -1 ? (real)-1 : v); }\n";
        }
        t += "\n" + init_head + "  state->surface = 0;\n}\n\n" + step_head + errors;
        t += "  state->surface = sliding_surface(e);\n";
        t += classic ? "  return equivalent_control(x, reference, e) - K * state->surface - SWITCHING * sgn(state->surface);\n}\n"
                     : "  return equivalent_control(x, reference, e) - K * state->surface -\n"
                       "         SWITCHING * sat(state->surface / PHI);\n}\n";
        break;
      }
      case ControllerKind::fuzzy:
        t += common_functions(false) + "\n" + fuzzy_map();
        t += "\n" + init_head + "  state->surface = 0;\n}\n\n" + step_head + errors;
        t += "  state->surface = sliding_surface(e);\n"
             "  return equivalent_control(x, reference, e) - K * state->surface +\n"
             "         OUTPUT_SCALE * diagonal_map(INPUT_SCALE * state->surface);\n}\n";
        break;
      case ControllerKind::super_twisting: {
        t += common_functions(true) + "\n" + constant("K1", g.super_twisting.k1, "V/(rad/s^2)^(1/2)") +
             constant("K2", g.super_twisting.k2, "V/s") + constant("H", spec.sample_time_s, "s");
        if (has_limit()) t += constant("U_MAX", spec.u_max_v, "V: v is kept within +-U_MAX (anti-windup)");
        const std::string sqrt_fn = single() ? "sqrtf" : "sqrt";
        t += "\n" + init_head + "  state->surface = 0;\n  state->integral = 0;\n}\n\n" + step_head + errors;
        t += "  real s, u, v;\n  s = sliding_surface(e);\n  state->surface = s;\n";
        t += "  u = equivalent_control(x, reference, e) - K1 * " + sqrt_fn + "(s < 0 ? -s : s) * sgn(s) + state->integral;\n";
        t += "  /* v' = -k2 sgn(S), held over the coming sample like the command */\n";
        t += "  v = state->integral - K2 * sgn(s) * H;\n";
        if (has_limit()) t += "  if (v < -U_MAX) v = -U_MAX;\n  else if (U_MAX < v) v = U_MAX;\n";
        t += "  state->integral = v;\n  return u;\n}\n";
        break;
      }
      case ControllerKind::pid:
        t += constant("KP", g.pid.kp, "V/rad") + constant("KI", g.pid.ki, "V/(rad s)") +
             constant("KD", g.pid.kd, "V s/rad") + constant("H", spec.sample_time_s, "s");
        if (has_limit()) t += constant("U_MAX", spec.u_max_v, "V: the integral stops while u is beyond it");
        t += "\n" + init_head + "  state->integral = 0;\n}\n\n" + step_head;
        t += "  const real e = x[0] - reference[0];\n  const real de = x[1] - reference[1];\n";
        t += "  const real u = -(KP * e + KI * state->integral + KD * de);\n";
        if (has_limit()) {
          t += "  /* conditional integration: no integrating of the error that pushes u further out */\n";
          t += "  const int saturated_low = u <= -U_MAX && e > 0;\n  const int saturated_high = u >= U_MAX && e < 0;\n";
          t += "  if (!saturated_low && !saturated_high) state->integral += e * H;\n";
        } else {
          t += "  state->integral += e * H;\n";
        }
        t += "  return u;\n}\n";
        break;
    }
    return t;
  }

  [[nodiscard]] std::string source() const {
    std::string t = "/* " + spec.name + ".c: the law of " + spec.name + ".h (see there), written by fuzzysmc " +
                    spec.version + ". */\n#include \"" + spec.name + ".h\"\n";
    if (spec.kind == ControllerKind::super_twisting) t += "\n#include <math.h>\n";
    t += "\ntypedef " + real + " real;\n\n" + law();
    return t;
  }

  [[nodiscard]] std::string check() const {
    const std::string n = spec.name;
    std::ostringstream c;
    c << "/* " << n << "_check.c: replays " << n << "_vectors.txt (inputs and the u of fuzzysmc's C++ controller)\n"
      << " * through " << n << "_step and fails unless every |u - u_ref| <= " << format_number(c_check_tolerance(spec.precision))
      << " scale. Written by fuzzysmc " << spec.version << ".\n"
      << " *   cc -std=c99 -Wall -Wextra -Werror -pedantic " << n << ".c " << n << "_check.c -lm -o " << n << "_check\n"
      << " *   ./" << n << "_check " << n << "_vectors.txt\n */\n";
    c << "#include <stdio.h>\n\n#include \"" << n << ".h\"\n\n";
    c << "static double magnitude(double v) { return v < 0 ? -v : v; }\n\n";
    c << "int main(int argc, char **argv) {\n"
      << "  const char *path = argc > 1 ? argv[1] : \"" << n << "_vectors.txt\";\n"
      << "  const double tolerance = " << lit_double(c_check_tolerance(spec.precision)) << ";\n"
      << "  FILE *file = fopen(path, \"r\");\n"
      << "  " << n << "_state state;\n"
      << "  long count = 0;\n  double worst = 0;\n  long worst_at = -1;\n  char line[512];\n"
      << "  if (!file) {\n    fprintf(stderr, \"" << n << "_check: cannot open %s\\n\", path);\n    return 2;\n  }\n"
      << "  " << n << "_init(&state);\n"
      << "  while (fgets(line, sizeof line, file)) {\n"
      << "    double v[10];\n    " << real << " x[3], r[4], u;\n    double relative;\n    int i;\n"
      << "    if (line[0] == '#') continue;\n"
      << "    if (sscanf(line, \"%lf %lf %lf %lf %lf %lf %lf %lf %lf %lf\", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5],\n"
      << "               &v[6], &v[7], &v[8], &v[9]) != 10) {\n"
      << "      fprintf(stderr, \"" << n << "_check: %s: unreadable line %ld\\n\", path, count + 1);\n"
      << "      fclose(file);\n      return 2;\n    }\n"
      << "    if (v[7] != 0) " << n << "_init(&state);\n"
      << "    for (i = 0; i < 3; ++i) x[i] = (" << real << ")v[i];\n"
      << "    for (i = 0; i < 4; ++i) r[i] = (" << real << ")v[3 + i];\n"
      << "    u = " << n << "_step(&state, x, r);\n"
      << "    relative = magnitude((double)u - v[8]) / v[9];\n"
      << "    if (!(relative <= worst)) {\n      worst = relative;\n      worst_at = count;\n    }\n"
      << "    ++count;\n  }\n  fclose(file);\n"
      << "  printf(\"" << n << ": %ld vectors, max |u - u_ref| / scale = %.3g at vector %ld (allowed %.0e)\\n\", count, worst,\n"
      << "         worst_at + 1, tolerance);\n"
      << "  return count > 0 && worst <= tolerance ? 0 : 1;\n}\n";
    return c.str();
  }

  [[nodiscard]] static std::string lit_double(double v) { return Literal(CPrecision::double_precision)(v); }
};

// ---- the vectors -------------------------------------------------------------------------------

//! The size of the terms u is summed from, for the relative tolerance (c_export.hpp).
struct ScaleOf {
  const CControllerSpec& spec;
  double integral_bound = 0.0;  // |v| (super-twisting) or ki |I| (PID) can reach by now

  double operator()(const ControlInput& in) {
    const ControllerGains& g = spec.gains;
    const ThirdOrderPlant& m = spec.model;
    const TrackingError e = tracking_error(in);
    const Eigen::Vector3d& x = in.state;
    const auto surface_size = [&](const SlidingSurface& s) {
      return std::abs(e.acceleration) + std::abs(s.c1 * e.velocity) + std::abs(s.c0 * e.position);
    };
    const auto ueq_size = [&](const SlidingSurface& s) {
      return (std::abs(in.reference.jerk) + std::abs(m.a2 * x[2]) + std::abs(m.a1 * x[1]) + std::abs(m.a0 * x[0]) +
              std::abs(s.c1 * e.acceleration) + std::abs(s.c0 * e.velocity)) /
             std::abs(m.b0);
    };
    switch (spec.kind) {
      case ControllerKind::classic:
        return ueq_size(g.classic.surface) + g.classic.k * surface_size(g.classic.surface) + g.classic.epsilon +
               g.classic.disturbance_bound / std::abs(m.b0);
      case ControllerKind::boundary:
        return ueq_size(g.boundary.surface) + g.boundary.k * surface_size(g.boundary.surface) + g.boundary.epsilon +
               g.boundary.disturbance_bound / std::abs(m.b0);
      case ControllerKind::fuzzy:
        return ueq_size(g.fuzzy.surface) + g.fuzzy.k * surface_size(g.fuzzy.surface) + 3.0 * g.fuzzy.output_scale;
      case ControllerKind::super_twisting: {
        const double size = ueq_size(g.super_twisting.surface) +
                            g.super_twisting.k1 * std::sqrt(surface_size(g.super_twisting.surface)) + integral_bound;
        integral_bound = std::min(integral_bound + g.super_twisting.k2 * spec.sample_time_s, spec.u_max_v);
        return size;
      }
      case ControllerKind::pid: {
        const double size = g.pid.kp * std::abs(e.position) + integral_bound + g.pid.kd * std::abs(e.velocity);
        integral_bound += g.pid.ki * std::abs(e.position) * spec.sample_time_s;
        return size;
      }
    }
    return 1.0;
  }
};

std::string vectors_text(const CControllerSpec& spec, std::size_t count, std::uint64_t seed) {
  Scenario s;
  s.plant = spec.model;
  s.controller_model = spec.model;
  s.gains = spec.gains;
  s.simulation.sample_time_s = spec.sample_time_s;
  s.simulation.u_max_v = spec.u_max_v;
  const std::unique_ptr<Controller> controller = make_controller(spec.kind, s);  // the reference law
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> decade(-7.0, -1.0);
  std::string text =
      "# " + spec.name + ": " + std::to_string(count) + " steps of fuzzysmc's C++ " + std::string(to_string(spec.kind)) +
      " controller, seed " + std::to_string(seed) + ", in runs of " + std::to_string(run_length) +
      " from init.\n# y y' y'' y_d y_d' y_d'' y_d''' init u scale\n";
  ScaleOf scale_of{.spec = spec};
  for (std::size_t i = 0; i < count; ++i) {
    const bool init = i % run_length == 0;
    if (init) {
      controller->reset();
      scale_of.integral_bound = 0.0;
    }
    // The inputs the C code will see: rounded to float for a float controller, so that the C++ law
    // and the C one start from the same numbers and differ by their arithmetic alone.
    const auto seen = [single = spec.precision == CPrecision::single_precision](double v) {
      return single ? static_cast<double>(static_cast<float>(v)) : v;
    };
    ControlInput in;
    in.reference = {.position = seen(unit(random)), .velocity = seen(2.0 * unit(random)),
                    .acceleration = seen(20.0 * unit(random)), .jerk = seen(200.0 * unit(random))};
    // Errors from 1e-7 to 0.1 rad (and the rates the surface weighs like them), so that S ranges
    // from deep inside the boundary layer and the fuzzy universe to far beyond them.
    const double size = std::pow(10.0, decade(random));
    in.state = Eigen::Vector3d(seen(in.reference.position + size * unit(random)),
                               seen(in.reference.velocity + 50.0 * size * unit(random)),
                               seen(in.reference.acceleration + 2500.0 * size * unit(random)));
    const double scale = scale_of(in);
    const double u = controller->compute(in).u;
    text += format_number(in.state[0]) + " " + format_number(in.state[1]) + " " + format_number(in.state[2]) + " " +
            format_number(in.reference.position) + " " + format_number(in.reference.velocity) + " " +
            format_number(in.reference.acceleration) + " " + format_number(in.reference.jerk) + (init ? " 1 " : " 0 ") +
            format_number(u) + " " + format_number(scale) + "\n";
  }
  return text;
}

void validate_spec(const CControllerSpec& spec) {
  check_c_identifier(spec.name);
  validate(spec.model, "model");
  require_positive(spec.sample_time_s, "simulation.sample_time_s");
  require_positive_or_infinite(spec.u_max_v, "simulation.u_max_v");
  const ControllerGains& g = spec.gains;
  switch (spec.kind) {
    case ControllerKind::classic: validate(g.classic, "controllers.classic"); break;
    case ControllerKind::boundary: validate(g.boundary, "controllers.boundary"); break;
    case ControllerKind::fuzzy: validate(g.fuzzy, "controllers.fuzzy"); break;
    case ControllerKind::super_twisting: validate(g.super_twisting, "controllers.super_twisting"); break;
    case ControllerKind::pid: validate(g.pid, "controllers.pid"); break;
  }
}

}  // namespace

double c_check_tolerance(CPrecision precision) noexcept {
  return precision == CPrecision::single_precision ? 1e-5 : 1e-12;
}

CExport export_c(const CControllerSpec& spec, std::size_t vectors, std::uint64_t seed) {
  validate_spec(spec);
  if (vectors < 1) throw InputError("export_c: at least one vector");
  const Emitter emitter{.spec = spec, .lit = Literal(spec.precision), .real = spec.name + "_real"};
  return {.header = emitter.header(), .source = emitter.source(), .check = emitter.check(),
          .vectors = vectors_text(spec, vectors, seed)};
}

}  // namespace fsmc::io
