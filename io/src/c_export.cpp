// The C99 export of a controller (c_export.hpp): the frame every law shares (the header, init, the
// check program, the vectors) around the law's own text (core/c_law_text.hpp, written by each
// law's file); the constants are the C++ controller's own numbers in the shortest text that reads
// back to the same value (double), or rounded once to float.
#include "fsmc/io/c_export.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <sstream>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/core/c_law_text.hpp"
#include "fsmc/core/gain_fields.hpp"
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

//! The law's own C text (laws/<name>.cpp) of the spec's kind.
CLawText law_text(const CControllerSpec& spec, const CLawWriter& writer) {
  return visit_law(spec.kind, [&]<ControllerKind K>(LawTag<K>) { return Law<K>::c_text(writer, gains_of<K>(spec.gains)); });
}

struct Emitter {
  const CControllerSpec& spec;
  CLawWriter writer;
  CLawText text;     // the law's share
  std::string real;  // the typedef's name, NAME_real

  [[nodiscard]] std::string lit(double value) const { return writer.literal(value); }
  [[nodiscard]] bool single() const { return writer.single(); }
  [[nodiscard]] bool has_limit() const { return writer.has_limit(); }
  [[nodiscard]] bool sliding() const { return controller_gain_fields(spec.kind).front().in_surface; }
  [[nodiscard]] bool integrating() const { return text.integrates; }

  //! The gains of the law, one "name = value unit" a line, for the header comment.
  [[nodiscard]] std::string gains_lines() const {
    ControllerGains values = spec.gains;  // the table reaches a member through a non-const reference
    std::string t;
    for (const ControllerGainField& f : controller_gain_fields(spec.kind)) {
      const bool unitless = f.unit == "1";
      t += " *   " + std::string(f.name) + " = " + format_number(f.value(values)) +
           (unitless ? "" : " " + std::string(f.unit)) + "\n";
    }
    return t;
  }

  [[nodiscard]] std::string header() const {
    const std::string n = spec.name;
    const std::string N = upper(n);
    std::ostringstream h;
    h << "/* " << n << ".h: the " << to_string(spec.kind) << " controller as C99.\n *\n";
    std::istringstream prov(spec.provenance);
    for (std::string l; std::getline(prov, l);) h << " * " << l << "\n";
    h << " *\n * Law: " << text.equation << "\n";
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
      << (text.needs_sqrt ? " Needs libm: sqrt" + std::string(single() ? "f" : "") + " (link -lm)." : " Needs no libm.")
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
    for (const CStateMember& member : text.state) {
      std::string declared = std::string(member.name) + ";";
      declared.resize(std::max<std::size_t>(declared.size() + 1, 11), ' ');  // the comments line up
      h << "  " << real << " " << declared << "/* " << member.comment << " */\n";
    }
    h << "} " << n << "_state;\n\n";
    h << "void " << n << "_init(" << n << "_state *state);\n";
    h << real << " " << n << "_step(" << n << "_state *state, const " << real << " x[3], const " << real
      << " reference[4]);\n\n#endif\n";
    return h.str();
  }

  //! The law's definitions, NAME_init (every state member to 0) and NAME_step around its body.
  [[nodiscard]] std::string law() const {
    const std::string n = spec.name;
    std::string t = text.definitions + "\n" + "void " + n + "_init(" + n + "_state *state) {\n";
    for (const CStateMember& m : text.state) t += "  state->" + std::string(m.name) + " = 0;\n";
    t += "}\n\nreal " + n + "_step(" + n + "_state *state, const real x[3], const real reference[4]) {\n";
    return t + text.step + "}\n";
  }

  [[nodiscard]] std::string source() const {
    std::string t = "/* " + spec.name + ".c: the law of " + spec.name + ".h (see there), written by fuzzysmc " +
                    spec.version + ". */\n#include \"" + spec.name + ".h\"\n";
    if (text.needs_sqrt) t += "\n#include <math.h>\n";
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

  [[nodiscard]] std::string lit_double(double v) const {
    return CLawWriter(false, spec.model, spec.sample_time_s, spec.u_max_v).literal(v);
  }
};

// ---- the vectors -------------------------------------------------------------------------------

//! The size of the terms u is summed from, for the relative tolerance (c_export.hpp), as the
//! law says (its term_size); `integral_bound` is what its integrator can have reached by now.
struct ScaleOf {
  const CControllerSpec& spec;
  double integral_bound = 0.0;

  double operator()(const ControlInput& in) {
    const TermSizeInput terms{.input = in, .model = spec.model, .sample_time_s = spec.sample_time_s,
                              .u_max_v = spec.u_max_v};
    return visit_law(spec.kind, [&]<ControllerKind K>(LawTag<K>) {
      return Law<K>::term_size(gains_of<K>(spec.gains), terms, integral_bound);
    });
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
  validate_law_gains(spec.kind, spec.gains);
}

}  // namespace

double c_check_tolerance(CPrecision precision) noexcept {
  return precision == CPrecision::single_precision ? 1e-5 : 1e-12;
}

CExport export_c(const CControllerSpec& spec, std::size_t vectors, std::uint64_t seed) {
  validate_spec(spec);
  if (vectors < 1) throw InputError("export_c: at least one vector");
  const CLawWriter writer(spec.precision == CPrecision::single_precision, spec.model, spec.sample_time_s, spec.u_max_v);
  const Emitter emitter{.spec = spec, .writer = writer, .text = law_text(spec, writer), .real = spec.name + "_real"};
  return {.header = emitter.header(), .source = emitter.source(), .check = emitter.check(),
          .vectors = vectors_text(spec, vectors, seed)};
}

}  // namespace fsmc::io
