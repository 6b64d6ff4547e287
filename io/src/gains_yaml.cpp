#include "fsmc/io/gains_yaml.hpp"

#include <algorithm>
#include <sstream>

#include "fsmc/core/errors.hpp"
#include "fsmc/io/results.hpp"

namespace fsmc::io {

namespace {

std::string surface_line(const SlidingSurface& s) {
  return "    surface: {c0: " + format_number(s.c0) + ", c1: " + format_number(s.c1) + "}\n";
}

std::string key(const char* name, double value) { return std::string("    ") + name + ": " + format_number(value) + "\n"; }

// Key order and spelling follow read_controllers() in scenario_yaml.cpp (and paper.yaml).
std::string controller_block(const ControllerGains& g, ControllerKind kind) {
  std::string text = "  " + std::string(to_string(kind)) + ":\n";
  switch (kind) {
    case ControllerKind::classic:
      validate(g.classic, "controllers.classic");
      text += surface_line(g.classic.surface) + key("k", g.classic.k) + key("epsilon", g.classic.epsilon) +
              key("disturbance_bound", g.classic.disturbance_bound);
      break;
    case ControllerKind::boundary:
      validate(g.boundary, "controllers.boundary");
      text += surface_line(g.boundary.surface) + key("k", g.boundary.k) + key("epsilon", g.boundary.epsilon) +
              key("disturbance_bound", g.boundary.disturbance_bound) + key("phi", g.boundary.phi);
      break;
    case ControllerKind::fuzzy:
      validate(g.fuzzy, "controllers.fuzzy");
      text += surface_line(g.fuzzy.surface) + key("k", g.fuzzy.k) + key("input_scale", g.fuzzy.input_scale) +
              key("output_scale", g.fuzzy.output_scale) + key("spread_alpha", g.fuzzy.spread_alpha);
      break;
    case ControllerKind::super_twisting:
      validate(g.super_twisting, "controllers.super_twisting");
      text += surface_line(g.super_twisting.surface) + key("k1", g.super_twisting.k1) + key("k2", g.super_twisting.k2);
      break;
    case ControllerKind::pid:
      validate(g.pid, "controllers.pid");
      text += key("kp", g.pid.kp) + key("ki", g.pid.ki) + key("kd", g.pid.kd);
      break;
  }
  return text;
}

}  // namespace

std::string gains_to_yaml(const ControllerGains& gains, std::span<const ControllerKind> kinds,
                          const std::string& comment) {
  if (kinds.empty()) throw InputError("gains_to_yaml: no controller listed");
  std::string text;
  if (!comment.empty()) {
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);) text += line.empty() ? "#\n" : "# " + line + "\n";
  }
  text += "controllers:\n";
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    if (std::find(kinds.begin(), kinds.begin() + static_cast<std::ptrdiff_t>(i), kinds[i]) !=
        kinds.begin() + static_cast<std::ptrdiff_t>(i))
      throw InputError("gains_to_yaml: the " + std::string(to_string(kinds[i])) + " controller is listed twice");
    text += controller_block(gains, kinds[i]);
  }
  return text;
}

}  // namespace fsmc::io
