// One-input Mamdani rule bases in the two text formats other fuzzy tools read and write:
//   FLL, fuzzylite's own language (`Engine:`, `InputVariable:`, `term: NAME Ramp 1 2`, `rule: if
//       S is A then U is B`), and
//   FIS, MATLAB's Fuzzy Logic Toolbox text format ([System], [Input1], [Output1], [Rules]).
// What they carry is exactly what fuzzy_rule_base.hpp computes: one input, one output, terms that
// are triangles, trapezoids and shoulders (fuzzylite's Ramp), min implication, max aggregation and
// the centroid, which both tools sample at a resolution and fuzzysmc integrates exactly.
//
// Writing: every number in the shortest text that reads back to the same double, so that reading
// a written file gives back the same rule base. The input variable's values are clamped to its
// range, as MATLAB does and fuzzylite does with `lock-range: true`; the FLL says so, and a FIS
// file writes a shoulder as a trapezoid flat to the range's end with its outer foot beyond it
// (MATLAB has no shoulder term), which is the same set for every clamped input.
#pragma once

#include <string>

#include "fsmc/core/fuzzy_rule_base.hpp"

namespace fsmc::io {

struct FuzzyFileText {
  std::string name;     //!< the engine's / system's name (letters, digits, '_' and '.')
  std::string comment;  //!< written as comment lines at the top ('#' in FLL, '%' in FIS); may be empty
  int resolution = 1000;  //!< the centroid's resolution the FLL asks fuzzylite for (FIS has none)
};

//! The rule base as FLL text. InputError when a name cannot be written (empty, or a character
//! other than letters, digits, '_' and '.').
[[nodiscard]] std::string rule_base_to_fll(const fuzzy::MamdaniRuleBase& rule_base, const FuzzyFileText& text);

//! The rule base as FIS text (MATLAB's format, Version=2.0). InputError as rule_base_to_fll().
[[nodiscard]] std::string rule_base_to_fis(const fuzzy::MamdaniRuleBase& rule_base, const FuzzyFileText& text);

}  // namespace fsmc::io

namespace fsmc::io {

// ---- reading ------------------------------------------------------------------------------------
// A file is read into a MamdaniRuleBase when it is one: one input, one output, one rule block;
// terms Triangle, Trapezoid and Ramp (FLL; `Triangle a b c [1]`: a height, if given, must be 1),
// trimf, trapmf and fuzzylite's rampmf (FIS); min implication, max aggregation, centroid; rules
// `if IN is A then OUT is B` (FLL, `with 1` allowed) or `i, o (1) : 1` (FIS). Anything else (a
// Takagi-Sugeno system, a second input or output, another term, norm, activation or
// defuzzifier, a hedge, a connective or a weight) is refused with one line
// "file:line: what is unsupported". The input is clamped to its range (MATLAB's behaviour and
// fuzzylite's `lock-range: true`). When no rule fires the output is the FLL `default:` (`nan`,
// fuzzylite's usual, becomes 0: a command must be a number) or, for FIS, the middle of the
// output range (MATLAB's).

//! The rule base of FLL text; `source` names the file in messages.
[[nodiscard]] fuzzy::MamdaniRuleBase parse_fll(const std::string& text, const std::string& source);
//! The rule base of FIS text.
[[nodiscard]] fuzzy::MamdaniRuleBase parse_fis(const std::string& text, const std::string& source);
//! The rule base of a file: FIS when its extension is .fis or its first section is [System],
//! FLL otherwise (.fll, or text that starts with `Engine:`). InputError "file:line: ..." or
//! "file: ..." on any problem.
[[nodiscard]] fuzzy::MamdaniRuleBase load_rule_base(const std::string& file);

}  // namespace fsmc::io
