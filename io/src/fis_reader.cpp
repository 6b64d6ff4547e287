// The FIS reader (parse_fis, fuzzy_interchange.hpp): MATLAB's Fuzzy Logic Toolbox text, strict,
// line by line, and saying on which line what fuzzysmc cannot run. A [Section] line opens a
// section; [System], [Input1] and [Output1] hold Key=value lines, [Rules] one rule a line.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fsmc/io/fuzzy_interchange.hpp"
#include "fuzzy_reader_parts.hpp"

namespace fsmc::io {

namespace detail::fis {

namespace {

using fuzzy::LinguisticVariable;

enum class Section { none, system, input, output, rules };

//! What the lines read so far have said.
struct Reading {
  Section section = Section::none;
  LinguisticVariable in;
  LinguisticVariable out;
  bool have_in = false;
  bool have_out = false;
  bool have_range_in = false;
  bool have_range_out = false;
  std::vector<fuzzy::Rule> rules;
};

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

//! `[name]`: the section its lines belong to; one input and one output only.
void enter_section(Reading& r, const std::string& name, const Place& at) {
  if (name == "System") {
    r.section = Section::system;
  } else if (name == "Input1") {
    r.section = Section::input;
    r.have_in = true;
  } else if (name == "Output1") {
    r.section = Section::output;
    r.have_out = true;
  } else if (name == "Rules") {
    r.section = Section::rules;
  } else if (name.rfind("Input", 0) == 0) {
    at.unsupported("a second input ([" + name + "])");
  } else if (name.rfind("Output", 0) == 0) {
    at.unsupported("a second output ([" + name + "])");
  } else {
    at.fail("unknown section [" + name + "]");
  }
}

//! A [Rules] line, "input, output (weight) : connective", e.g. "1, 7 (1) : 1", on the terms read
//! so far (MATLAB writes [Rules] last).
fuzzy::Rule rule_of(std::string_view line, const Reading& r, const Place& at) {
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
  if (static_cast<std::size_t>(i) > r.in.terms.size() || static_cast<std::size_t>(o) > r.out.terms.size())
    at.fail("rule: term " + std::to_string(static_cast<std::size_t>(i) > r.in.terms.size() ? i : o) + " does not exist");
  return {.input_term = static_cast<std::size_t>(i - 1), .output_term = static_cast<std::size_t>(o - 1)};
}

//! A Key=value of [System]: the kind of system, which must be the one fuzzysmc runs.
void check_system_key(const std::string& key, std::string_view value, const Place& at) {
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
}

//! `MFk='name':'type',[params]`: a term of `var`.
void read_membership_function(LinguisticVariable& var, const std::string& key, std::string_view value, const Place& at) {
  const auto sep = value.find("':'");
  const auto comma = value.find("',");
  if (sep == std::string_view::npos || comma == std::string_view::npos || comma < sep || value.empty() || value.front() != '\'')
    at.fail(key + ": expected 'name':'type',[numbers], got '" + std::string(value) + "'");
  const std::string name(value.substr(1, sep - 1));
  const std::string type = lower(value.substr(sep + 3, comma - sep - 3));
  var.term_names.push_back(name);
  var.terms.push_back(term_shape(at, name, type, bracketed(value.substr(comma + 2), at, key)));
}

//! A Key=value of [Input1] or [Output1].
void read_variable_key(Reading& r, const std::string& key, std::string_view value, const Place& at) {
  const bool input = r.section == Section::input;
  LinguisticVariable& var = input ? r.in : r.out;
  if (key == "Name") {
    var.name = unquoted(value, at, key);
  } else if (key == "Range") {
    const auto range = bracketed(value, at, key);
    if (range.size() != 2) at.fail("Range: expected [min max]");
    var.universe = {.min = range[0], .max = range[1]};
    (input ? r.have_range_in : r.have_range_out) = true;
  } else if (key == "NumMFs") {
    whole(value, at, key);
  } else if (key.rfind("MF", 0) == 0) {
    read_membership_function(var, key, value, at);
  } else {
    at.fail("unknown key '" + key + "'");
  }
}

//! One line that is neither blank nor a comment.
void read_line(Reading& r, std::string_view line, const Place& at) {
  if (line.front() == '[' && line.back() == ']') {
    enter_section(r, std::string(line.substr(1, line.size() - 2)), at);
  } else if (r.section == Section::none) {
    at.fail("expected [System] first");
  } else if (r.section == Section::rules) {
    r.rules.push_back(rule_of(line, r, at));
  } else {
    const KeyValue kv = at.key_value(line, '=', "Key=value");
    if (r.section == Section::system)
      check_system_key(kv.key, kv.value, at);
    else
      read_variable_key(r, kv.key, kv.value, at);
  }
}

fuzzy::MamdaniRuleBase read_rule_base(const std::string& text, const std::string& source) {
  Reading r;
  Place at{.source = source};
  for (std::string_view line : lines_of(text)) {
    ++at.line;
    line = trimmed(line);
    if (!line.empty() && line[0] != '%' && line[0] != '#') read_line(r, line, at);
  }
  at.line = 1;  // what is missing is nowhere: the messages point at the file's start
  if (!r.have_in) at.fail("no [Input1]");
  if (!r.have_out) at.fail("no [Output1]");
  if (!r.have_range_in || !r.have_range_out) at.fail("a variable has no Range");
  if (r.rules.empty()) at.fail("no rules");
  // MATLAB's output when no rule fires: the middle of the output range.
  const double middle = 0.5 * (r.out.universe.min + r.out.universe.max);
  return built(source, std::move(r.in), std::move(r.out), std::move(r.rules), middle);
}

}  // namespace

}  // namespace detail::fis

fuzzy::MamdaniRuleBase parse_fis(const std::string& text, const std::string& source) {
  return detail::fis::read_rule_base(text, source);
}

}  // namespace fsmc::io
