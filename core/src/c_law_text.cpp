#include "fsmc/core/c_law_text.hpp"

#include <charconv>
#include <cmath>


namespace fsmc {

bool CLawWriter::has_limit() const noexcept { return std::isfinite(u_max_v_); }

std::string CLawWriter::literal(double value) const {
  char buffer[40];
  const auto result = single_ ? std::to_chars(buffer, buffer + sizeof buffer, static_cast<float>(value))
                              : std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string text(buffer, result.ptr);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return single_ ? text + "f" : text;
}

std::string CLawWriter::constant(std::string_view name, double value, std::string_view comment) const {
  return "static const real " + std::string(name) + " = " + literal(value) + ";  /* " + std::string(comment) + " */\n";
}

std::string CLawWriter::sliding_functions(const SlidingSurface& s, bool with_sgn) const {
  const ThirdOrderPlant& m = model_;
  std::string t = constant("C0", s.c0, "1/s^2") + constant("C1", s.c1, "1/s");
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

std::string CLawWriter::tracking_errors() {
  return "  real e[3];\n  e[0] = x[0] - reference[0];\n  e[1] = x[1] - reference[1];\n  e[2] = x[2] - reference[2];\n";
}

double surface_terms_size(const TermSizeInput& in, const SlidingSurface& s) noexcept {
  const TrackingError e = tracking_error(in.input);
  return std::abs(e.acceleration) + std::abs(s.c1 * e.velocity) + std::abs(s.c0 * e.position);
}

double equivalent_control_size(const TermSizeInput& in, const SlidingSurface& s) noexcept {
  const TrackingError e = tracking_error(in.input);
  const Eigen::Vector3d& x = in.input.state;
  const ThirdOrderPlant& m = in.model;
  return (std::abs(in.input.reference.jerk) + std::abs(m.a2 * x[2]) + std::abs(m.a1 * x[1]) + std::abs(m.a0 * x[0]) +
          std::abs(s.c1 * e.acceleration) + std::abs(s.c0 * e.velocity)) /
         std::abs(m.b0);
}

}  // namespace fsmc
