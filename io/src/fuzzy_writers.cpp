// FLL and FIS writers of a one-input Mamdani rule base (fuzzy_interchange.hpp).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/io/fuzzy_interchange.hpp"

namespace fsmc::io {

namespace {

using fuzzy::LinguisticVariable;
using fuzzy::MamdaniRuleBase;
using fuzzy::Trapezoid;

//! Both tools split their lines at blanks and quotes: a name is letters, digits, '_' and '.'.
const std::string& checked_name(const std::string& name, const std::string& what) {
  const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.';
  });
  if (!ok) throw InputError(what + " '" + name + "' cannot be written: expected letters, digits, '_' or '.'");
  return name;
}

std::string comment_lines(const std::string& comment, const char* mark) {
  std::string text;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) text += line.empty() ? std::string(mark) + "\n" : std::string(mark) + " " + line + "\n";
  return text;
}

std::string numbers(std::initializer_list<double> values) {
  std::string text;
  for (double v : values) text += (text.empty() ? "" : " ") + format_number(v);
  return text;
}

// FLL: a shoulder is fuzzylite's Ramp (start -> end: 0 at start, 1 at end, flat beyond), whose
// formula is ours: (d - x) / (d - c) falling, (x - a) / (b - a) rising.
std::string fll_term(const std::string& name, const Trapezoid& t) {
  const bool left_open = std::isinf(t.a);
  const bool right_open = std::isinf(t.d);
  if (left_open && !right_open && t.c < t.d) return name + " Ramp " + numbers({t.d, t.c});
  if (right_open && !left_open && t.a < t.b) return name + " Ramp " + numbers({t.a, t.b});
  if (!left_open && !right_open && t.b == t.c) return name + " Triangle " + numbers({t.a, t.b, t.d});
  return name + " Trapezoid " + numbers({t.a, t.b, t.c, t.d});
}

std::string fll_variable_terms(const LinguisticVariable& v) {
  std::string text;
  for (std::size_t i = 0; i < v.terms.size(); ++i)
    text += "  term: " + fll_term(checked_name(v.term_names[i], "term"), v.terms[i]) + "\n";
  return text;
}

// FIS: MATLAB has no shoulder, so an infinite end becomes a trapezoid whose flat part reaches the
// range's end and whose outer foot lies beyond it: the same set on the range, where inputs are
// clamped and outputs integrated. The foot is a real slope (a < b, c < d), not a vertical edge:
// Octave's readfis refuses a trapmf without one (MATLAB's takes either).
std::string fis_term(const std::string& name, Trapezoid t, const fuzzy::Universe& u) {
  const double width = u.max - u.min;
  if (std::isinf(t.a)) {
    t.b = std::min(t.c, u.min);
    t.a = t.b - width;
  }
  if (std::isinf(t.d)) {
    t.c = std::max(t.b, u.max);
    t.d = t.c + width;
  }
  if (t.b == t.c && t.a < t.b && t.c < t.d) return "'" + name + "':'trimf',[" + numbers({t.a, t.b, t.d}) + "]";
  return "'" + name + "':'trapmf',[" + numbers({t.a, t.b, t.c, t.d}) + "]";
}

std::string fis_variable(const char* section, const LinguisticVariable& v) {
  std::string text = std::string("[") + section + "]\nName='" + checked_name(v.name, "variable") + "'\nRange=[" +
                     numbers({v.universe.min, v.universe.max}) + "]\nNumMFs=" + std::to_string(v.terms.size()) + "\n";
  for (std::size_t i = 0; i < v.terms.size(); ++i)
    text += "MF" + std::to_string(i + 1) + "=" + fis_term(checked_name(v.term_names[i], "term"), v.terms[i], v.universe) + "\n";
  return text + "\n";
}

}  // namespace

std::string rule_base_to_fll(const MamdaniRuleBase& rb, const FuzzyFileText& text) {
  const LinguisticVariable& in = rb.input();
  const LinguisticVariable& out = rb.output();
  if (text.resolution < 1) throw InputError("FLL: the centroid's resolution must be >= 1");
  std::string fll = comment_lines(text.comment, "#");
  fll += "Engine: " + checked_name(text.name, "engine") + "\n";
  fll += "InputVariable: " + checked_name(in.name, "variable") + "\n";
  fll += "  enabled: true\n  range: " + numbers({in.universe.min, in.universe.max}) + "\n";
  // fuzzysmc clamps the input to its range (so does MATLAB); lock-range asks fuzzylite to do the same.
  fll += "  lock-range: true\n" + fll_variable_terms(in);
  fll += "OutputVariable: " + checked_name(out.name, "variable") + "\n";
  fll += "  enabled: true\n  range: " + numbers({out.universe.min, out.universe.max}) + "\n";
  fll += "  lock-range: false\n  aggregation: Maximum\n  defuzzifier: Centroid " + std::to_string(text.resolution) + "\n";
  fll += "  default: " + format_number(rb.default_output()) + "\n  lock-previous: false\n" + fll_variable_terms(out);
  fll += "RuleBlock: rules\n  enabled: true\n  conjunction: none\n  disjunction: none\n";
  fll += "  implication: Minimum\n  activation: General\n";
  for (const fuzzy::Rule& r : rb.rules())
    fll += "  rule: if " + in.name + " is " + in.term_names[r.input_term] + " then " + out.name + " is " +
           out.term_names[r.output_term] + "\n";
  return fll;
}

std::string rule_base_to_fis(const MamdaniRuleBase& rb, const FuzzyFileText& text) {
  std::string fis = comment_lines(text.comment, "%");
  fis += "[System]\nName='" + checked_name(text.name, "system") + "'\nType='mamdani'\nVersion=2.0\n";
  fis += "NumInputs=1\nNumOutputs=1\nNumRules=" + std::to_string(rb.rules().size()) + "\n";
  fis += "AndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\nDefuzzMethod='centroid'\n\n";
  fis += fis_variable("Input1", rb.input()) + fis_variable("Output1", rb.output());
  fis += "[Rules]\n";
  // "input term, output term (weight) : connective", terms counted from 1; 1 is AND (one input).
  for (const fuzzy::Rule& r : rb.rules())
    fis += std::to_string(r.input_term + 1) + ", " + std::to_string(r.output_term + 1) + " (1) : 1\n";
  return fis;
}

}  // namespace fsmc::io
