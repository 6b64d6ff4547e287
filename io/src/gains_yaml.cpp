#include "fsmc/io/gains_yaml.hpp"

#include <algorithm>
#include <sstream>
#include <string>
#include <string_view>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/gain_fields.hpp"
#include "fsmc/io/results.hpp"

namespace fsmc::io {

namespace {

std::string key(std::string_view name, double value) {
  return "    " + std::string(name) + ": " + format_number(value) + "\n";
}

//! The keys of the kind's gain_fields.hpp table, in its order, which is the reader's.
std::string controller_block(const ControllerGains& g, ControllerKind kind) {
  validate_law_gains(kind, g);
  ControllerGains values = g;  // the table reaches a member through a non-const reference
  std::string text = "  " + std::string(to_string(kind)) + ":\n", surface;
  for (const ControllerGainField& f : controller_gain_fields(kind))
    if (f.in_surface) surface += (surface.empty() ? "" : ", ") + std::string(f.name) + ": " + format_number(f.value(values));
  if (!surface.empty()) text += "    surface: {" + surface + "}\n";
  for (const ControllerGainField& f : controller_gain_fields(kind))
    if (!f.in_surface) text += key(f.name, f.value(values));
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
