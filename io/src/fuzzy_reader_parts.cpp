// What the FLL and FIS readers share (fuzzy_reader_parts.hpp), and load_rule_base(), which picks
// one of them for a file (fuzzy_interchange.hpp).
#include "fuzzy_reader_parts.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/core/parse_number.hpp"
#include "fsmc/core/word_list.hpp"
#include "fsmc/io/fuzzy_interchange.hpp"
#include "fsmc/io/text_file.hpp"

namespace fsmc::io {

namespace detail {

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> w;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
    if (j > i) w.push_back(s.substr(i, j - i));
    i = j;
  }
  return w;
}

std::string lower(std::string_view s) {
  std::string t(s);
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return t;
}

std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const auto end = std::min(text.find('\n', start), text.size());
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

void Place::fail(const std::string& what) const {
  throw InputError(source + ":" + std::to_string(line) + ": " + what, InputPlace{.file = source, .line = line});
}

void Place::unsupported(const std::string& what) const {
  fail(what + " is unsupported (fuzzysmc runs one-input Mamdani rule bases: triangle, trapezoid and "
              "shoulder terms, min implication, max aggregation, centroid)");
}

double Place::number(std::string_view text, const std::string& what) const {
  const auto v = to_number(trimmed(text));
  if (!v) fail(what + ": expected a number, got '" + quoted_excerpt(text) + "'");
  return *v;
}

KeyValue Place::key_value(std::string_view text, char separator, const std::string& form) const {
  const auto split = text.find(separator);
  if (split == std::string_view::npos) fail("expected '" + form + "', got '" + std::string(text) + "'");
  return {.key = std::string(trimmed(text.substr(0, split))), .value = trimmed(text.substr(split + 1))};
}

fuzzy::Trapezoid term_shape(const Place& at, const std::string& name, const std::string& type, const std::vector<double>& p) {
  const auto need = [&](std::size_t n, std::size_t with_height) {
    if (p.size() != n && p.size() != with_height)
      at.fail("term '" + name + "': " + type + " takes " + std::to_string(n) + " numbers, got " + std::to_string(p.size()));
    if (with_height != n && p.size() == with_height && p.back() != 1.0)
      at.unsupported("term '" + name + "': a height of " + format_number(p.back()) + " (other than 1)");
  };
  const auto finite = [&](std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
      if (std::isnan(p[i])) at.fail("term '" + name + "': parameter " + std::to_string(i + 1) + " is nan");
  };
  fuzzy::Trapezoid t;
  if (type == "triangle" || type == "trimf") {
    need(3, type == "triangle" ? 4 : 3);
    finite(3);
    t = {p[0], p[1], p[1], p[2]};
  } else if (type == "trapezoid" || type == "trapmf") {
    need(4, type == "trapezoid" ? 5 : 4);
    finite(4);
    t = {p[0], p[1], p[2], p[3]};
  } else if (type == "ramp" || type == "rampmf") {
    need(2, type == "ramp" ? 3 : 2);
    finite(2);
    // Ramp start -> end: 0 at start, 1 at end and beyond; a shoulder either way.
    if (!(std::isfinite(p[0]) && std::isfinite(p[1])) || p[0] == p[1])
      at.fail("term '" + name + "': a ramp needs two different finite ends, got " + format_number(p[0]) + " and " +
              format_number(p[1]));
    const double inf = std::numeric_limits<double>::infinity();
    t = p[0] < p[1] ? fuzzy::Trapezoid{p[0], p[1], inf, inf} : fuzzy::Trapezoid{-inf, -inf, p[1], p[0]};
  } else {
    at.unsupported("term '" + name + "' of type " + type);
  }
  // An infinite foot makes the edge flat all the way, as in fuzzylite: a shoulder.
  if (t.a == -std::numeric_limits<double>::infinity()) t.b = t.a;
  if (t.d == std::numeric_limits<double>::infinity()) t.c = t.d;
  if (!(t.a <= t.b && t.b <= t.c && t.c <= t.d && t.a < t.d))
    at.fail("term '" + name + "': its points must be in increasing order, got " + fuzzy::to_string(t));
  if ((std::isinf(t.a) && t.a > 0) || (std::isinf(t.d) && t.d < 0) || (std::isinf(t.a) != std::isinf(t.b) && t.a != t.b) ||
      (std::isinf(t.c) != std::isinf(t.d) && t.c != t.d))
    at.fail("term '" + name + "': an infinite end must be a shoulder (-inf -inf or inf inf), got " + fuzzy::to_string(t));
  return t;
}

fuzzy::MamdaniRuleBase built(const std::string& source, fuzzy::LinguisticVariable in, fuzzy::LinguisticVariable out,
                             std::vector<fuzzy::Rule> rules, double default_output) {
  try {
    return fuzzy::MamdaniRuleBase(std::move(in), std::move(out), std::move(rules), default_output);
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

}  // namespace detail

namespace {

//! The largest rule-base file: ours are about 2 kB.
constexpr std::size_t max_rule_base_bytes = 1u << 20;

}  // namespace

fuzzy::MamdaniRuleBase load_rule_base(const std::string& file) {
  const std::string text = read_text_file(file, max_rule_base_bytes);
  const std::string extension = detail::lower(std::filesystem::path(file).extension().string());
  if (extension == ".fis") return parse_fis(text, file);
  if (extension == ".fll") return parse_fll(text, file);
  // By content: the first line that is neither blank nor a comment.
  for (std::string_view line : detail::lines_of(text)) {
    line = detail::trimmed(line);
    if (line.empty() || line[0] == '#' || line[0] == '%') continue;
    return line.rfind("[System]", 0) == 0 ? parse_fis(text, file) : parse_fll(text, file);
  }
  throw InputError(file + ": empty: expected an FLL or FIS rule base");
}

}  // namespace fsmc::io
