// Internal to fsmc::io: what the FLL reader (fll_reader.cpp) and the FIS reader (fis_reader.cpp)
// share: cutting text into lines and words, the "file:line: " of every message, a term's shape
// from its tool's parameters, and the rule base built with the file named on its own complaints.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "fsmc/core/fuzzy_rule_base.hpp"
#include "trimmed.hpp"

namespace fsmc::io::detail {

//! The words of `s`, split at blanks and tabs.
[[nodiscard]] std::vector<std::string_view> words(std::string_view s);

[[nodiscard]] std::string lower(std::string_view s);

//! The lines of `text` without their '\n', line n at index n - 1; a final '\n' ends the last line
//! rather than starting an empty one.
[[nodiscard]] std::vector<std::string_view> lines_of(std::string_view text);

//! A line split at its first `separator` into a trimmed key and a trimmed value.
struct KeyValue {
  std::string key;
  std::string_view value;
};

//! Where the reader is: "file:line: " on every message.
struct Place {
  const std::string& source;
  std::size_t line = 0;
  [[noreturn]] void fail(const std::string& what) const;
  [[noreturn]] void unsupported(const std::string& what) const;
  //! A number as either tool writes it: decimal, exponent, "inf", "-inf", "nan" (any case, as
  //! from_chars reads them).
  [[nodiscard]] double number(std::string_view text, const std::string& what) const;
  //! The line's `text` split as KeyValue says; without `separator`, fails "expected '<form>', got
  //! '<text>'".
  [[nodiscard]] KeyValue key_value(std::string_view text, char separator, const std::string& form) const;
};

//! The trapezoid of a term given as its tool's parameters; `type` already lower case.
[[nodiscard]] fuzzy::Trapezoid term_shape(const Place& at, const std::string& name, const std::string& type,
                                          const std::vector<double>& p);

//! A rule base with the file named on a problem the rule base itself finds (no line to point at).
[[nodiscard]] fuzzy::MamdaniRuleBase built(const std::string& source, fuzzy::LinguisticVariable in,
                                           fuzzy::LinguisticVariable out, std::vector<fuzzy::Rule> rules,
                                           double default_output);

}  // namespace fsmc::io::detail
