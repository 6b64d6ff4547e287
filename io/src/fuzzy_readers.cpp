// FLL and FIS readers (fuzzy_interchange.hpp): strict, line by line, and saying on which line
// what fuzzysmc cannot run.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/core/parse_number.hpp"
#include "fsmc/core/word_list.hpp"
#include "fsmc/io/fuzzy_interchange.hpp"
#include "fsmc/io/text_file.hpp"

namespace fsmc::io {

namespace {

using fuzzy::LinguisticVariable;
using fuzzy::Trapezoid;

//! The largest rule-base file: ours are about 2 kB.
constexpr std::size_t max_rule_base_bytes = 1u << 20;

std::string_view trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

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

//! Where the reader is: "file:line: " on every message.
struct Place {
  const std::string& source;
  std::size_t line = 0;
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source + ":" + std::to_string(line) + ": " + what, InputPlace{.file = source, .line = line});
  }
  [[noreturn]] void unsupported(const std::string& what) const {
    fail(what + " is unsupported (fuzzysmc runs one-input Mamdani rule bases: triangle, trapezoid and "
                "shoulder terms, min implication, max aggregation, centroid)");
  }
  //! A number as either tool writes it: decimal, exponent, "inf", "-inf", "nan" (any case, as
  //! from_chars reads them).
  double number(std::string_view text, const std::string& what) const {
    const auto v = to_number(trimmed(text));
    if (!v) fail(what + ": expected a number, got '" + quoted_excerpt(text) + "'");
    return *v;
  }
};

//! The trapezoid of a term given as its tool's parameters; `type` already lower case.
Trapezoid term_shape(const Place& at, const std::string& name, const std::string& type, const std::vector<double>& p) {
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
  Trapezoid t;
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
    t = p[0] < p[1] ? Trapezoid{p[0], p[1], inf, inf} : Trapezoid{-inf, -inf, p[1], p[0]};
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

//! A rule base with the file named on a problem the rule base itself finds (no line to point at).
fuzzy::MamdaniRuleBase built(const std::string& source, LinguisticVariable in, LinguisticVariable out,
                             std::vector<fuzzy::Rule> rules, double default_output) {
  try {
    return fuzzy::MamdaniRuleBase(std::move(in), std::move(out), std::move(rules), default_output);
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

std::size_t term_index(const LinguisticVariable& v, std::string_view name, const Place& at) {
  const auto it = std::find(v.term_names.begin(), v.term_names.end(), name);
  if (it == v.term_names.end()) at.fail("rule: variable " + v.name + " has no term '" + std::string(name) + "'");
  return static_cast<std::size_t>(it - v.term_names.begin());
}

// ---- FLL ----------------------------------------------------------------------------------------

fuzzy::MamdaniRuleBase read_fll(const std::string& text, const std::string& source) {
  enum class Block { none, engine, input, output, rules };
  Block block = Block::none;
  std::optional<LinguisticVariable> in;
  std::optional<LinguisticVariable> out;
  bool have_range_in = false;
  bool have_range_out = false;
  bool have_rule_block = false;
  bool have_defuzzifier = false;
  double default_output = 0.0;
  struct PendingRule {
    std::size_t line;
    std::string text;
  };
  std::vector<PendingRule> rule_lines;
  Place at{.source = source};

  std::size_t start = 0;
  while (start < text.size()) {
    const auto end = std::min(text.find('\n', start), text.size());
    ++at.line;
    std::string_view line(text.data() + start, end - start);
    start = end + 1;
    line = trimmed(line.substr(0, line.find('#')));  // '#' starts a comment, as in fuzzylite
    if (line.empty()) continue;
    const auto colon = line.find(':');
    if (colon == std::string_view::npos) at.fail("expected 'key: value', got '" + std::string(line) + "'");
    const std::string key(trimmed(line.substr(0, colon)));
    const std::string_view value = trimmed(line.substr(colon + 1));

    if (key == "Engine") {
      block = Block::engine;
    } else if (key == "InputVariable" || key == "OutputVariable") {
      const bool input = key == "InputVariable";
      if ((input ? in : out).has_value()) at.unsupported("a second " + key);
      if (value.empty()) at.fail(key + ": a name is needed");
      (input ? in : out) = LinguisticVariable{.name = std::string(value), .universe = {}, .term_names = {}, .terms = {}};
      block = input ? Block::input : Block::output;
    } else if (key == "RuleBlock") {
      if (have_rule_block) at.unsupported("a second RuleBlock");
      have_rule_block = true;
      block = Block::rules;
    } else if (block == Block::none) {
      at.fail("'" + key + "' before Engine:");
    } else if (key == "description") {
      // free text
    } else if (key == "enabled") {
      if (value != "true") at.unsupported("enabled: " + std::string(value));
    } else if (block == Block::engine) {
      at.fail("unknown Engine key '" + key + "'");
    } else if (block == Block::input || block == Block::output) {
      LinguisticVariable& v = block == Block::input ? *in : *out;
      if (key == "range") {
        const auto w = words(value);
        if (w.size() != 2) at.fail("range: expected two numbers");
        v.universe = {.min = at.number(w[0], "range"), .max = at.number(w[1], "range")};
        (block == Block::input ? have_range_in : have_range_out) = true;
      } else if (key == "lock-range") {
        // The input is clamped either way (fuzzy_interchange.hpp); the output's centroid is
        // always inside the range, so locking it changes nothing.
        if (value != "true" && value != "false") at.fail("lock-range: expected true or false");
      } else if (key == "term") {
        const auto w = words(value);
        if (w.size() < 2) at.fail("term: expected 'NAME TYPE numbers...'");
        std::vector<double> p;
        for (std::size_t i = 2; i < w.size(); ++i) p.push_back(at.number(w[i], "term '" + std::string(w[0]) + "'"));
        v.term_names.emplace_back(w[0]);
        v.terms.push_back(term_shape(at, std::string(w[0]), lower(w[1]), p));
      } else if (block == Block::output && (key == "aggregation" || key == "accumulation")) {
        if (value == "none") at.unsupported(key + ": none (a Takagi-Sugeno system)");
        if (value != "Maximum") at.unsupported(key + ": " + std::string(value));
      } else if (block == Block::output && key == "defuzzifier") {
        const auto w = words(value);
        if (w.empty()) at.fail("defuzzifier: a name is needed");
        if (w[0] == "WeightedAverage" || w[0] == "WeightedSum")
          at.unsupported("defuzzifier: " + std::string(w[0]) + " (a Takagi-Sugeno system)");
        if (w[0] != "Centroid") at.unsupported("defuzzifier: " + std::string(w[0]));
        if (w.size() > 2) at.fail("defuzzifier: expected 'Centroid [resolution]'");
        have_defuzzifier = true;  // the resolution is fuzzylite's; fuzzysmc integrates exactly
      } else if (block == Block::output && key == "default") {
        const double d = at.number(value, "default");
        default_output = std::isnan(d) ? 0.0 : d;
        if (std::isinf(d)) at.fail("default: expected a finite number or nan");
      } else if (block == Block::output && (key == "lock-previous" || key == "lock-valid")) {
        if (value != "false") at.unsupported(key + ": " + std::string(value));
      } else {
        at.fail("unknown " + std::string(block == Block::input ? "InputVariable" : "OutputVariable") + " key '" + key + "'");
      }
    } else {  // rule block
      if (key == "conjunction" || key == "disjunction") {
        // one input: no rule can combine two propositions (a connective is refused in the rule)
      } else if (key == "implication") {
        if (value != "Minimum") at.unsupported("implication: " + std::string(value));
      } else if (key == "activation") {
        if (value != "General") at.unsupported("activation: " + std::string(value));
      } else if (key == "rule") {
        rule_lines.push_back({at.line, std::string(value)});
      } else {
        at.fail("unknown RuleBlock key '" + key + "'");
      }
    }
  }
  at.line = 1;
  if (!in) at.fail("no InputVariable");
  if (!out) at.fail("no OutputVariable");
  if (!have_range_in) at.fail("InputVariable " + in->name + " has no range");
  if (!have_range_out) at.fail("OutputVariable " + out->name + " has no range");
  if (!have_defuzzifier) at.fail("OutputVariable " + out->name + " has no defuzzifier");
  if (rule_lines.empty()) at.fail("no rules");

  std::vector<fuzzy::Rule> rules;
  for (const PendingRule& r : rule_lines) {
    at.line = r.line;
    auto w = words(r.text);
    // if IN is A then OUT is B [with W]
    if (w.size() == 10 && w[8] == "with") {
      if (at.number(w[9], "rule weight") != 1.0) at.unsupported("a rule weight other than 1");
      w.resize(8);
    }
    for (std::string_view word : w)
      if (word == "and" || word == "or") at.unsupported("a rule connective ('" + std::string(word) + "')");
    for (std::string_view word : w)
      if (word == "not" || word == "very" || word == "somewhat" || word == "seldom" || word == "extremely" || word == "any")
        at.unsupported("the hedge '" + std::string(word) + "'");
    if (w.size() != 8 || w[0] != "if" || w[2] != "is" || w[4] != "then" || w[6] != "is")
      at.fail("rule: expected 'if " + in->name + " is TERM then " + out->name + " is TERM', got '" + r.text + "'");
    if (w[1] != in->name) at.fail("rule: unknown input variable '" + std::string(w[1]) + "'");
    if (w[5] != out->name) at.fail("rule: unknown output variable '" + std::string(w[5]) + "'");
    rules.push_back({.input_term = term_index(*in, w[3], at), .output_term = term_index(*out, w[7], at)});
  }
  return built(source, std::move(*in), std::move(*out), std::move(rules), default_output);
}

// ---- FIS ----------------------------------------------------------------------------------------

//! 'text' without its quotes.
std::string unquoted(std::string_view v, const Place& at, const std::string& key) {
  v = trimmed(v);
  if (v.size() < 2 || v.front() != '\'' || v.back() != '\'') at.fail(key + ": expected a quoted text, got '" + std::string(v) + "'");
  return std::string(v.substr(1, v.size() - 2));
}

//! [a b c] as numbers.
std::vector<double> bracketed(std::string_view v, const Place& at, const std::string& key) {
  v = trimmed(v);
  if (v.size() < 2 || v.front() != '[' || v.back() != ']') at.fail(key + ": expected [numbers], got '" + std::string(v) + "'");
  std::string inner(v.substr(1, v.size() - 2));
  std::replace(inner.begin(), inner.end(), ',', ' ');
  std::vector<double> p;
  for (std::string_view w : words(inner)) p.push_back(at.number(w, key));
  return p;
}

//! A whole number written as fuzzylite writes it too ("7" or "7.000").
long whole(std::string_view text, const Place& at, const std::string& what) {
  const double v = at.number(text, what);
  if (!(v == std::trunc(v) && std::abs(v) < 1e9)) at.fail(what + ": expected a whole number, got '" + std::string(text) + "'");
  return static_cast<long>(v);
}

fuzzy::MamdaniRuleBase read_fis(const std::string& text, const std::string& source) {
  enum class Section { none, system, input, output, rules };
  Section section = Section::none;
  LinguisticVariable in;
  LinguisticVariable out;
  bool have_in = false;
  bool have_out = false;
  bool have_range_in = false;
  bool have_range_out = false;
  std::vector<fuzzy::Rule> rules;
  Place at{.source = source};
  std::size_t start = 0;
  while (start < text.size()) {
    const auto end = std::min(text.find('\n', start), text.size());
    ++at.line;
    std::string_view line = trimmed(std::string_view(text.data() + start, end - start));
    start = end + 1;
    if (line.empty() || line[0] == '%' || line[0] == '#') continue;
    if (line.front() == '[' && line.back() == ']') {
      const std::string name(line.substr(1, line.size() - 2));
      if (name == "System") {
        section = Section::system;
      } else if (name == "Input1") {
        section = Section::input;
        have_in = true;
      } else if (name == "Output1") {
        section = Section::output;
        have_out = true;
      } else if (name == "Rules") {
        section = Section::rules;
      } else if (name.rfind("Input", 0) == 0) {
        at.unsupported("a second input ([" + name + "])");
      } else if (name.rfind("Output", 0) == 0) {
        at.unsupported("a second output ([" + name + "])");
      } else {
        at.fail("unknown section [" + name + "]");
      }
      continue;
    }
    if (section == Section::none) at.fail("expected [System] first");
    if (section == Section::rules) {
      // "input, output (weight) : connective", e.g. "1, 7 (1) : 1"
      const auto comma = line.find(',');
      const auto open = line.find('(');
      const auto close = line.find(')');
      const auto colon = line.find(':');
      if (comma == std::string_view::npos || open == std::string_view::npos || close == std::string_view::npos ||
          colon == std::string_view::npos || !(comma < open && open < close && close < colon))
        at.fail("rule: expected 'input, output (weight) : connective', got '" + std::string(line) + "'");
      const auto inputs = words(line.substr(0, comma));
      if (inputs.size() != 1) at.unsupported("a rule on " + std::to_string(inputs.size()) + " inputs");
      const auto outputs = words(line.substr(comma + 1, open - comma - 1));
      if (outputs.size() != 1) at.unsupported("a rule on " + std::to_string(outputs.size()) + " outputs");
      const long i = whole(inputs[0], at, "rule input term");
      const long o = whole(outputs[0], at, "rule output term");
      if (i < 0 || o < 0) at.unsupported("a negated term (NOT) in a rule");
      if (i == 0 || o == 0) at.unsupported("a rule without an input or output term (0)");
      if (at.number(line.substr(open + 1, close - open - 1), "rule weight") != 1.0) at.unsupported("a rule weight other than 1");
      whole(line.substr(colon + 1), at, "rule connective");  // 1 (and) or 2 (or): the same for one input
      if (static_cast<std::size_t>(i) > in.terms.size() || static_cast<std::size_t>(o) > out.terms.size())
        at.fail("rule: term " + std::to_string(static_cast<std::size_t>(i) > in.terms.size() ? i : o) + " does not exist");
      rules.push_back({.input_term = static_cast<std::size_t>(i - 1), .output_term = static_cast<std::size_t>(o - 1)});
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string_view::npos) at.fail("expected 'Key=value', got '" + std::string(line) + "'");
    const std::string key(trimmed(line.substr(0, eq)));
    const std::string_view value = trimmed(line.substr(eq + 1));
    if (section == Section::system) {
      const std::string v = lower(value);
      if (key == "Name" || key == "Version") {
      } else if (key == "Type") {
        if (v != "'mamdani'") at.unsupported("Type=" + std::string(value) + (v == "'sugeno'" ? " (Takagi-Sugeno)" : ""));
      } else if (key == "NumInputs" || key == "NumOutputs") {
        if (whole(value, at, key) != 1) at.unsupported(key + "=" + std::string(value));
      } else if (key == "NumRules") {
        whole(value, at, key);
      } else if (key == "AndMethod" || key == "ImpMethod") {
        if (v != "'min'") at.unsupported(key + "=" + std::string(value));
      } else if (key == "OrMethod" || key == "AggMethod") {
        if (v != "'max'") at.unsupported(key + "=" + std::string(value));
      } else if (key == "DefuzzMethod") {
        if (v != "'centroid'") at.unsupported(key + "=" + std::string(value));
      } else {
        at.fail("unknown [System] key '" + key + "'");
      }
      continue;
    }
    LinguisticVariable& var = section == Section::input ? in : out;
    if (key == "Name") {
      var.name = unquoted(value, at, key);
    } else if (key == "Range") {
      const auto r = bracketed(value, at, key);
      if (r.size() != 2) at.fail("Range: expected [min max]");
      var.universe = {.min = r[0], .max = r[1]};
      (section == Section::input ? have_range_in : have_range_out) = true;
    } else if (key == "NumMFs") {
      whole(value, at, key);
    } else if (key.rfind("MF", 0) == 0) {
      // MFk='name':'type',[params]
      const auto sep = value.find("':'");
      const auto comma = value.find("',");
      if (sep == std::string_view::npos || comma == std::string_view::npos || comma < sep || value.empty() ||
          value.front() != '\'')
        at.fail(key + ": expected 'name':'type',[numbers], got '" + std::string(value) + "'");
      const std::string name(value.substr(1, sep - 1));
      const std::string type = lower(value.substr(sep + 3, comma - sep - 3));
      var.term_names.push_back(name);
      var.terms.push_back(term_shape(at, name, type, bracketed(value.substr(comma + 2), at, key)));
    } else {
      at.fail("unknown key '" + key + "'");
    }
  }
  at.line = 1;
  if (!have_in) at.fail("no [Input1]");
  if (!have_out) at.fail("no [Output1]");
  if (!have_range_in || !have_range_out) at.fail("a variable has no Range");
  if (rules.empty()) at.fail("no rules");
  // MATLAB's output when no rule fires: the middle of the output range.
  const double middle = 0.5 * (out.universe.min + out.universe.max);
  return built(source, std::move(in), std::move(out), std::move(rules), middle);
}

}  // namespace

fuzzy::MamdaniRuleBase parse_fll(const std::string& text, const std::string& source) { return read_fll(text, source); }

fuzzy::MamdaniRuleBase parse_fis(const std::string& text, const std::string& source) { return read_fis(text, source); }

fuzzy::MamdaniRuleBase load_rule_base(const std::string& file) {
  const std::string text = read_text_file(file, max_rule_base_bytes);
  const std::string extension = lower(std::filesystem::path(file).extension().string());
  if (extension == ".fis") return parse_fis(text, file);
  if (extension == ".fll") return parse_fll(text, file);
  // By content: the first line that is neither blank nor a comment.
  std::size_t start = 0;
  while (start < text.size()) {
    const auto end = std::min(text.find('\n', start), text.size());
    const std::string_view line = trimmed(std::string_view(text.data() + start, end - start));
    start = end + 1;
    if (line.empty() || line[0] == '#' || line[0] == '%') continue;
    return line.rfind("[System]", 0) == 0 ? parse_fis(text, file) : parse_fll(text, file);
  }
  throw InputError(file + ": empty: expected an FLL or FIS rule base");
}

}  // namespace fsmc::io
