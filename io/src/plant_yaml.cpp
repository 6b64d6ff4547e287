#include "fsmc/io/plant_yaml.hpp"

#include <cctype>
#include <cmath>
#include <set>

#include "fsmc/core/errors.hpp"
#include "fsmc/io/results.hpp"
#include "fsmc/io/scenario_yaml.hpp"
#include "fsmc/io/text_file.hpp"
#include "fsmc/io/yaml_reader.hpp"

namespace fsmc::io {

namespace {

//! Keys are written bare, so they must be plain identifiers that YAML reads back as themselves.
void require_key(const std::string& key, const std::string& field) {
  bool plain = !key.empty() && (std::isalpha(static_cast<unsigned char>(key[0])) || key[0] == '_');
  for (const char c : key) plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!plain) throw InputError(field + ": expected a plain key (letters, digits, '_'), got '" + key + "'");
}

//! A YAML double-quoted scalar: backslash escapes for the quote, the backslash and control bytes.
std::string yaml_quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[(c >> 4) & 0xf];
      out += hex[c & 0xf];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

//! A number as YAML reads it back: the shortest round trip, `.inf` for infinity (an undetermined
//! standard error), `.nan` only where `nan_allowed` (a correlation of a fixed quantity); a NaN
//! elsewhere is a failed computation and never written.
std::string yaml_number(double value, const std::string& field, bool nan_allowed = false) {
  if (std::isnan(value)) {
    if (nan_allowed) return ".nan";
    throw InputError(field + ": expected a number, got nan (a failed computation is not written)");
  }
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  return format_number(value);
}

void append_comment(std::string& out, const std::string& comment) {
  if (comment.empty()) return;
  std::size_t start = 0;
  while (start <= comment.size()) {
    const auto end = comment.find('\n', start);
    out += "# " + comment.substr(start, end == std::string::npos ? std::string::npos : end - start) + "\n";
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

MotorExtras read_extras(YamlSection section) {
  MotorExtras e;
  e.voltage_limit_v = section.optional_number("voltage_limit_v", NumberRule::positive);
  e.viscous_friction = section.optional_number("viscous_friction", NumberRule::non_negative).value_or(0.0);
  e.coulomb_friction = section.optional_number("coulomb_friction", NumberRule::non_negative).value_or(0.0);
  e.coulomb_smoothing = section.optional_number("coulomb_smoothing", NumberRule::positive).value_or(e.coulomb_smoothing);
  section.finish();
  return e;
}

}  // namespace

std::string plant_to_yaml(const PlantRecord& record) {
  validate(record.plant);
  std::string out;
  append_comment(out, record.comment);
  const ThirdOrderPlant& p = record.plant;
  out += "plant: {a0: " + format_number(p.a0) + ", a1: " + format_number(p.a1) + ", a2: " + format_number(p.a2) +
         ", b0: " + format_number(p.b0) + "}\n";

  std::set<std::string> keys = {"plant", "correlation", "provenance"};
  for (const NumberSection& section : record.sections) {
    require_key(section.key, "plant record section");
    if (!keys.insert(section.key).second) throw InputError("plant record: section '" + section.key + "' repeats");
    std::set<std::string> names;
    out += section.key + ": {";
    for (std::size_t i = 0; i < section.values.size(); ++i) {
      const auto& [name, value] = section.values[i];
      require_key(name, section.key);
      if (!names.insert(name).second) throw InputError(section.key + ": key '" + name + "' repeats");
      out += (i == 0 ? "" : ", ") + name + ": " + yaml_number(value, section.key + "." + name);
    }
    out += "}\n";
  }

  if (!record.correlation_names.empty() || !record.correlation.empty()) {
    const std::size_t n = record.correlation_names.size();
    if (record.correlation.size() != n)
      throw InputError("correlation: expected " + std::to_string(n) + " rows, got " + std::to_string(record.correlation.size()));
    out += "correlation:\n  names: [";
    for (std::size_t i = 0; i < n; ++i) out += (i == 0 ? "" : ", ") + yaml_quoted(record.correlation_names[i]);
    out += "]\n  matrix:\n";
    for (const auto& row : record.correlation) {
      if (row.size() != n)
        throw InputError("correlation: expected rows of " + std::to_string(n) + " values, got " + std::to_string(row.size()));
      out += "    - [";
      for (std::size_t j = 0; j < n; ++j) out += (j == 0 ? "" : ", ") + yaml_number(row[j], "correlation", true);
      out += "]\n";
    }
  }

  if (!record.provenance.empty()) {
    out += "provenance:\n";
    std::set<std::string> names;
    for (const auto& [key, text] : record.provenance) {
      require_key(key, "provenance");
      if (!names.insert(key).second) throw InputError("provenance: key '" + key + "' repeats");
      out += "  " + key + ": " + yaml_quoted(text) + "\n";
    }
  }
  return out;
}

MotorModel parse_motor(const std::string& yaml_text, const std::string& source_name) {
  MotorModel model;
  try {
    YamlSection root = YamlSection::parse(yaml_text, source_name);
    model.parameters = read_motor_section(root.section("motor"));
    if (auto extras = root.optional_section("motor_extras")) model.extras = read_extras(*extras);
    // Other top-level keys (a scenario's geometry, motion, ...) are not this reader's business.
    root.finish_ignoring_the_rest();
    validate(model.parameters);
    validate(model.extras);
  } catch (const InputError& error) {
    const std::string message = error.what();
    if (message.rfind(source_name, 0) == 0) throw;
    throw InputError(source_name + ": " + message);
  }
  return model;
}

MotorModel load_motor(const std::string& file) { return parse_motor(read_text_file(file, max_yaml_file_bytes), file); }

}  // namespace fsmc::io
