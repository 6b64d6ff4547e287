// Strict, self-explaining reading of our YAML files. A `YamlSection` is one mapping of a file; each
// accessor takes a key, converts and checks its value, and on failure throws fsmc::InputError with
// one line that says where and what:
//   scenarios/paper.yaml:41: controllers.classic.k: expected a finite number, got 'fast'
// `finish()` rejects keys nobody asked for, so a mistyped key is an error rather than a silently
// ignored setting. Also errors: a key that appears twice in a mapping, a second YAML document in
// the file, text that is not valid UTF-8.
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/option_fields.hpp"

namespace fsmc::io {

//! Which numbers a key accepts: the options tables' rules (core/option_fields.hpp), one vocabulary.
using NumberRule = OptionRule;

class YamlSection {
public:
  //! The top-level mapping of `file` (read from disk); errors name the file.
  [[nodiscard]] static YamlSection load_file(const std::string& file);
  //! The top-level mapping of YAML text; `source_name` stands for the file in messages.
  [[nodiscard]] static YamlSection parse(const std::string& text, const std::string& source_name);

  [[nodiscard]] bool has(const std::string& key) const;
  [[nodiscard]] double number(const std::string& key, NumberRule rule = NumberRule::finite);
  [[nodiscard]] std::optional<double> optional_number(const std::string& key,
                                                      NumberRule rule = NumberRule::finite);
  [[nodiscard]] int integer(const std::string& key);
  [[nodiscard]] std::string text(const std::string& key);
  //! The text at `key` read by a library's parse_X(text, field), whose InputError names the key's
  //! path; it is given the key's file and line, like every other error of the reader.
  template <class Parse>
  [[nodiscard]] auto word(const std::string& key, Parse&& parse) {
    const std::string value = text(key);
    try {
      return parse(value, key_path(key));
    } catch (const InputError& error) {
      rethrow_at(key, error);
    }
  }
  //! A sequence of exactly `size` finite numbers, e.g. `start_mm: [250, 250]`.
  [[nodiscard]] std::vector<double> numbers(const std::string& key, std::size_t size);
  //! A sequence of one or more finite numbers, e.g. one per axis: `start: [0, 0.5]`.
  [[nodiscard]] std::vector<double> number_list(const std::string& key);
  //! A list of one or more such lists ([[0, 0], [0.1, 0.2]]), each of any length >= 1.
  [[nodiscard]] std::vector<std::vector<double>> number_lists(const std::string& key);
  [[nodiscard]] YamlSection section(const std::string& key);
  [[nodiscard]] std::optional<YamlSection> optional_section(const std::string& key);
  //! The mappings of a sequence, e.g. the legs.
  [[nodiscard]] std::vector<YamlSection> sections(const std::string& key);
  //! Marks an optional key as known without reading it.
  void allow(const std::string& key) const;
  //! Throws naming the first key that was never read, or a required key that is missing.
  void finish() const;
  //! For a mapping whose other keys are not this reader's business (a plant file's record, a
  //! scenario read as a motor file): throws only for a required key that is missing.
  void finish_ignoring_the_rest() const;

  //! "file:line: path.key: what" as an InputError.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  //! A library's InputError about what was read, whose key (InputError::place(), as
  //! validate(x, field) sets it; else the message's first words) is the field's path as this
  //! file spells it ("controllers.fuzzy.spread_alpha"), rethrown with the file and the line of
  //! that key below this section (or of the deepest part of the path the file holds; only the
  //! file when none of it is there, as for a default the file left out), its place set too.
  [[noreturn]] void rethrow_at_path(const InputError& error) const;
  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] const std::string& source() const noexcept { return *source_; }

private:
  YamlSection(YAML::Node node, std::string path, std::shared_ptr<const std::string> source);
  [[nodiscard]] YAML::Node require(const std::string& key);
  [[nodiscard]] std::string key_path(const std::string& key) const;
  [[noreturn]] void rethrow_at(const std::string& key, const InputError& error) const;
  [[noreturn]] void fail_at(const YAML::Node& node, const std::string& key, const std::string& what) const;
  //! The missing key of suspect_, as a typo of the near key (`typo`) or plainly missing.
  [[noreturn]] void throw_missing(bool typo) const;

  //! A required key that is missing, and the near key standing in for it until the reader shows
  //! whether that one is a typo (never asked for) or a real key (asked for later).
  struct Suspect {
    std::string missing;
    std::string present;
  };

  YAML::Node node_;
  std::string path_;                            // "controllers.classic"
  std::shared_ptr<const std::string> source_;  // the file name, shared by every section of the file
  mutable std::set<std::string> used_;
  std::optional<Suspect> suspect_;
};

}  // namespace fsmc::io
