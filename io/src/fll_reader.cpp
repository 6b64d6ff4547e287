// The FLL reader (parse_fll, fuzzy_interchange.hpp): fuzzylite's language, strict, line by line,
// and saying on which line what fuzzysmc cannot run. Each line is a 'key: value' of the block the
// last Engine:, InputVariable:, OutputVariable: or RuleBlock: line opened.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fsmc/io/fuzzy_interchange.hpp"
#include "fuzzy_reader_parts.hpp"

namespace fsmc::io {

namespace detail::fll {

namespace {

using fuzzy::LinguisticVariable;

enum class Block { none, engine, input, output, rules };

//! A rule line, read into a rule only once the whole file is: the variables and terms it names
//! may come after the RuleBlock, and a missing variable is the first thing to report.
struct PendingRule {
  std::size_t line;
  std::string text;
};

//! What the lines read so far have said.
struct Reading {
  Block block = Block::none;
  std::optional<LinguisticVariable> in;
  std::optional<LinguisticVariable> out;
  bool have_range_in = false;
  bool have_range_out = false;
  bool have_rule_block = false;
  bool have_defuzzifier = false;
  double default_output = 0.0;
  std::vector<PendingRule> rule_lines;

  //! The variable whose block this is (only while in an InputVariable or OutputVariable block).
  LinguisticVariable& variable() { return block == Block::input ? *in : *out; }
};

//! `InputVariable: NAME` or `OutputVariable: NAME`: the variable, and the block of its keys.
void start_variable(Reading& r, const std::string& key, std::string_view value, const Place& at) {
  const bool input = key == "InputVariable";
  std::optional<LinguisticVariable>& v = input ? r.in : r.out;
  if (v.has_value()) at.unsupported("a second " + key);
  if (value.empty()) at.fail(key + ": a name is needed");
  v = LinguisticVariable{.name = std::string(value), .universe = {}, .term_names = {}, .terms = {}};
  r.block = input ? Block::input : Block::output;
}

//! `term: NAME TYPE numbers...`
void read_term(LinguisticVariable& v, std::string_view value, const Place& at) {
  const auto w = words(value);
  if (w.size() < 2) at.fail("term: expected 'NAME TYPE numbers...'");
  std::vector<double> p;
  for (std::size_t i = 2; i < w.size(); ++i) p.push_back(at.number(w[i], "term '" + std::string(w[0]) + "'"));
  v.term_names.emplace_back(w[0]);
  v.terms.push_back(term_shape(at, std::string(w[0]), lower(w[1]), p));
}

//! `defuzzifier: Centroid [resolution]`; the resolution is fuzzylite's: fuzzysmc integrates exactly.
void check_defuzzifier(std::string_view value, const Place& at) {
  const auto w = words(value);
  if (w.empty()) at.fail("defuzzifier: a name is needed");
  if (w[0] == "WeightedAverage" || w[0] == "WeightedSum")
    at.unsupported("defuzzifier: " + std::string(w[0]) + " (a Takagi-Sugeno system)");
  if (w[0] != "Centroid") at.unsupported("defuzzifier: " + std::string(w[0]));
  if (w.size() > 2) at.fail("defuzzifier: expected 'Centroid [resolution]'");
}

//! A key only an OutputVariable has; false when `key` is none of them.
bool read_output_key(Reading& r, const std::string& key, std::string_view value, const Place& at) {
  if (key == "aggregation" || key == "accumulation") {
    if (value == "none") at.unsupported(key + ": none (a Takagi-Sugeno system)");
    if (value != "Maximum") at.unsupported(key + ": " + std::string(value));
  } else if (key == "defuzzifier") {
    check_defuzzifier(value, at);
    r.have_defuzzifier = true;
  } else if (key == "default") {
    const double d = at.number(value, "default");
    r.default_output = std::isnan(d) ? 0.0 : d;
    if (std::isinf(d)) at.fail("default: expected a finite number or nan");
  } else if (key == "lock-previous" || key == "lock-valid") {
    if (value != "false") at.unsupported(key + ": " + std::string(value));
  } else {
    return false;
  }
  return true;
}

//! A key of an InputVariable or OutputVariable block.
void read_variable_key(Reading& r, const std::string& key, std::string_view value, const Place& at) {
  LinguisticVariable& v = r.variable();
  if (key == "range") {
    const auto w = words(value);
    if (w.size() != 2) at.fail("range: expected two numbers");
    v.universe = {.min = at.number(w[0], "range"), .max = at.number(w[1], "range")};
    (r.block == Block::input ? r.have_range_in : r.have_range_out) = true;
  } else if (key == "lock-range") {
    // The input is clamped either way (fuzzy_interchange.hpp); the output's centroid is
    // always inside the range, so locking it changes nothing.
    if (value != "true" && value != "false") at.fail("lock-range: expected true or false");
  } else if (key == "term") {
    read_term(v, value, at);
  } else if (r.block != Block::output || !read_output_key(r, key, value, at)) {
    at.fail("unknown " + std::string(r.block == Block::input ? "InputVariable" : "OutputVariable") + " key '" + key + "'");
  }
}

//! A key of the RuleBlock; its rules wait for the end of the file (PendingRule says why).
void read_rule_block_key(Reading& r, const std::string& key, std::string_view value, const Place& at) {
  if (key == "conjunction" || key == "disjunction") {
    // one input: no rule can combine two propositions (a connective is refused in the rule)
  } else if (key == "implication") {
    if (value != "Minimum") at.unsupported("implication: " + std::string(value));
  } else if (key == "activation") {
    if (value != "General") at.unsupported("activation: " + std::string(value));
  } else if (key == "rule") {
    r.rule_lines.push_back({at.line, std::string(value)});
  } else {
    at.fail("unknown RuleBlock key '" + key + "'");
  }
}

//! One 'key: value' line: a key that opens a block, one any block may have, or one of its block.
void read_line(Reading& r, const KeyValue& line, const Place& at) {
  const std::string& key = line.key;
  const std::string_view value = line.value;
  if (key == "Engine") {
    r.block = Block::engine;
  } else if (key == "InputVariable" || key == "OutputVariable") {
    start_variable(r, key, value, at);
  } else if (key == "RuleBlock") {
    if (r.have_rule_block) at.unsupported("a second RuleBlock");
    r.have_rule_block = true;
    r.block = Block::rules;
  } else if (r.block == Block::none) {
    at.fail("'" + key + "' before Engine:");
  } else if (key == "description") {
    // free text
  } else if (key == "enabled") {
    if (value != "true") at.unsupported("enabled: " + std::string(value));
  } else if (r.block == Block::engine) {
    at.fail("unknown Engine key '" + key + "'");
  } else if (r.block == Block::rules) {
    read_rule_block_key(r, key, value, at);
  } else {
    read_variable_key(r, key, value, at);
  }
}

//! What a rule base needs and the file never said.
void check_complete(const Reading& r, const Place& at) {
  if (!r.in) at.fail("no InputVariable");
  if (!r.out) at.fail("no OutputVariable");
  if (!r.have_range_in) at.fail("InputVariable " + r.in->name + " has no range");
  if (!r.have_range_out) at.fail("OutputVariable " + r.out->name + " has no range");
  if (!r.have_defuzzifier) at.fail("OutputVariable " + r.out->name + " has no defuzzifier");
  if (r.rule_lines.empty()) at.fail("no rules");
}

std::size_t term_index(const LinguisticVariable& v, std::string_view name, const Place& at) {
  const auto it = std::find(v.term_names.begin(), v.term_names.end(), name);
  if (it == v.term_names.end()) at.fail("rule: variable " + v.name + " has no term '" + std::string(name) + "'");
  return static_cast<std::size_t>(it - v.term_names.begin());
}

//! `if IN is A then OUT is B [with 1]`
fuzzy::Rule rule_of(const std::string& text, const LinguisticVariable& in, const LinguisticVariable& out, const Place& at) {
  auto w = words(text);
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
    at.fail("rule: expected 'if " + in.name + " is TERM then " + out.name + " is TERM', got '" + text + "'");
  if (w[1] != in.name) at.fail("rule: unknown input variable '" + std::string(w[1]) + "'");
  if (w[5] != out.name) at.fail("rule: unknown output variable '" + std::string(w[5]) + "'");
  return {.input_term = term_index(in, w[3], at), .output_term = term_index(out, w[7], at)};
}

fuzzy::MamdaniRuleBase read_rule_base(const std::string& text, const std::string& source) {
  Reading r;
  Place at{.source = source};
  for (std::string_view line : lines_of(text)) {
    ++at.line;
    line = trimmed(line.substr(0, line.find('#')));  // '#' starts a comment, as in fuzzylite
    if (!line.empty()) read_line(r, at.key_value(line, ':', "key: value"), at);
  }
  at.line = 1;  // what is missing is nowhere: the messages point at the file's start
  check_complete(r, at);
  std::vector<fuzzy::Rule> rules;
  for (const PendingRule& pending : r.rule_lines) {
    at.line = pending.line;
    rules.push_back(rule_of(pending.text, *r.in, *r.out, at));
  }
  return built(source, std::move(*r.in), std::move(*r.out), std::move(rules), r.default_output);
}

}  // namespace

}  // namespace detail::fll

fuzzy::MamdaniRuleBase parse_fll(const std::string& text, const std::string& source) {
  return detail::fll::read_rule_base(text, source);
}

}  // namespace fsmc::io
