#include "fsmc/io/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

#include <yaml-cpp/eventhandler.h>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/printf_string.hpp"
#include "fsmc/io/text_file.hpp"

namespace fsmc::io {

namespace {

std::string location(const std::string& source, const YAML::Mark& mark) {
  if (mark.is_null()) return source;
  return source + ":" + std::to_string(mark.line + 1);
}

//! The same place as data (InputError::place()), `key` the YAML path of what is wrong.
InputPlace place_of(const std::string& source, const YAML::Mark& mark, std::string key) {
  InputPlace place{.file = source, .key = std::move(key)};
  if (!mark.is_null()) {
    place.line = static_cast<std::size_t>(mark.line) + 1;
    place.column = static_cast<std::size_t>(mark.column) + 1;
  }
  return place;
}

//! Counts the documents of a text, up to two, and where the second starts. (Not YAML::LoadAll:
//! yaml-cpp 0.7 makes endless empty documents of a text starting with ',' and dies of bad_alloc
//! at 4 GB; the fuzzer, tests/fuzz, found it.)
class DocumentCounter : public YAML::EventHandler {
public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents == 2) second = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

  int documents = 0;
  YAML::Mark second;
};

//! The byte offset of the first invalid UTF-8 sequence (overlong forms, surrogates and code
//! points above U+10FFFF included), or npos when the text is valid.
std::size_t invalid_utf8_at(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto byte = static_cast<unsigned char>(text[i]);
    std::size_t length = byte < 0x80 ? 1 : (byte >> 5) == 0x6 ? 2 : (byte >> 4) == 0xe ? 3 : (byte >> 3) == 0x1e ? 4 : 0;
    if (length == 0 || i + length > text.size()) return i;
    char32_t code = length == 1 ? byte : byte & (0x7f >> length);
    for (std::size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next >> 6) != 0x2) return i;
      code = (code << 6) | (next & 0x3f);
    }
    const char32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < smallest[length] || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return i;
    i += length;
  }
  return std::string_view::npos;
}

//! The 1-based line of a byte offset.
std::size_t line_of(std::string_view text, std::size_t offset) {
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

//! What the reader refuses in the text itself, before YAML sees it: bytes that are not UTF-8
//! (anywhere, comments included: a file in another encoding would be misread elsewhere too),
//! and anything but blank and comment lines after a document end marker `...` (yaml-cpp takes a
//! directive there silently, as the start of a document no reader would see).
void check_text(std::string_view text, const std::string& source) {
  if (const auto at = invalid_utf8_at(text); at != std::string_view::npos)
    throw InputError(source + ":" + std::to_string(line_of(text, at)) + ": expected UTF-8 text, got the byte 0x" +
                     printf_string("%02X", static_cast<unsigned>(static_cast<unsigned char>(text[at]))) +
                     " (save the file as UTF-8)");
  std::size_t end_line = 0, line = 0;
  for (std::size_t start = 0; start < text.size(); ++line) {
    const std::size_t stop = std::min(text.find('\n', start), text.size());
    // The line without its comment and trailing blanks ("... # the end" is an end marker).
    std::string_view content = text.substr(start, stop - start);
    start = stop + 1;
    content = content.substr(0, content.find('#'));
    while (!content.empty() && (content.back() == ' ' || content.back() == '\t' || content.back() == '\r')) content.remove_suffix(1);
    if (end_line == 0) {
      if (content == "...") end_line = line + 1;
      continue;
    }
    if (!content.empty())
      throw InputError(source + ":" + std::to_string(line + 1) + ": text after the document's end ('...' at line " +
                       std::to_string(end_line) + "); a file holds one document");
  }
}

YamlSection parse_root(const std::string& text, const std::string& source, auto make) {
  check_text(text, source);
  YAML::Node root;
  DocumentCounter counter;
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    while (counter.documents < 2 && parser.HandleNextDocument(counter)) {
    }
    root = YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    throw InputError(location(source, error.mark) + ": malformed YAML: " + error.msg);
  }
  // A second document would be ignored by every reader: an error, as an unknown key is.
  if (counter.documents > 1)
    throw InputError(location(source, counter.second) + ": a second YAML document ('---'); a file holds one");
  if (!root.IsMap()) throw InputError(source + ": expected a YAML mapping at the top level");
  return make(root);
}

//! The rule as a file's message says it ("expected a finite number > 0, got 'x'"); the values are
//! those of OptionRule's keeps(), the one definition of each rule.
const char* yaml_rule_text(NumberRule rule) {
  switch (rule) {
    case NumberRule::any: return "a number";
    case NumberRule::finite: return "a finite number";
    case NumberRule::positive: return "a finite number > 0";
    case NumberRule::non_negative: return "a finite number >= 0";
    case NumberRule::positive_or_infinite: return "a number > 0 (or .inf)";
    case NumberRule::fraction: return "a number in [0, 1]";
    case NumberRule::step_fraction: return "a number in (0, 1]";
    case NumberRule::at_least_one: return "a number >= 1";
  }
  return "a number";
}

//! Levenshtein distance, to recognise a mistyped key.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string scalar_text(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace

YamlSection::YamlSection(YAML::Node node, std::string path, std::shared_ptr<const std::string> source)
    : node_(std::move(node)), path_(std::move(path)), source_(std::move(source)) {
  // yaml-cpp keeps both entries of a repeated key and answers with the first: an error here.
  std::map<std::string, int> lines;
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) fail_at(entry.first, "?", "expected a plain key, got " + scalar_text(entry.first));
    const auto [at, inserted] = lines.emplace(entry.first.Scalar(), entry.first.Mark().line + 1);
    if (!inserted)
      fail_at(entry.first, at->first, "the key appears twice (first at line " + std::to_string(at->second) + ")");
  }
}

YamlSection YamlSection::parse(const std::string& text, const std::string& source_name) {
  auto source = std::make_shared<const std::string>(source_name);
  return parse_root(text, source_name, [&](const YAML::Node& root) { return YamlSection(root, "", source); });
}

YamlSection YamlSection::load_file(const std::string& file) {
  return parse(read_text_file(file, max_yaml_file_bytes), file);
}

std::string YamlSection::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void YamlSection::fail_at(const YAML::Node& node, const std::string& key, const std::string& what) const {
  throw InputError(location(*source_, node.Mark()) + ": " + key_path(key) + ": " + what,
                   place_of(*source_, node.Mark(), key_path(key)));
}

void YamlSection::rethrow_at(const std::string& key, const InputError& error) const {
  const YAML::Node value = node_[key];
  const YAML::Mark mark = (value.IsDefined() ? value : node_).Mark();
  throw InputError(location(*source_, mark) + ": " + error.what(), place_of(*source_, mark, key_path(key)));
}

void YamlSection::rethrow_at_path(const InputError& error) const {
  // The path the library names: its error's key (validate(x, field) sets it), or for an older
  // thrower the message's first words when they read as one.
  const std::string message = error.what();
  std::string path = error.place().key;
  if (path.empty()) path = message.substr(0, message.find(": "));
  const bool is_path = path.size() <= message.size() && !path.empty() &&
                       path.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.[]") ==
                           std::string::npos;
  YAML::Node at;  // the deepest node of the path found (reset, never assigned: assignment writes into the tree)
  if (is_path) {
    YAML::Node here = node_;
    std::istringstream parts(path);
    for (std::string part; std::getline(parts, part, '.');) {
      const auto bracket = part.find('[');
      const std::string key = part.substr(0, bracket);
      if (!here.IsMap() || !here[key].IsDefined()) break;
      here.reset(here[key]);
      at.reset(here);
      if (bracket == std::string::npos) continue;
      const std::size_t index = std::strtoul(part.c_str() + bracket + 1, nullptr, 10);
      if (!here.IsSequence() || index >= here.size()) break;
      here.reset(here[index]);
      at.reset(here);
    }
  }
  if (!at.IsDefined()) throw InputError(*source_ + ": " + message, InputPlace{.file = *source_, .key = path});
  throw InputError(location(*source_, at.Mark()) + ": " + message, place_of(*source_, at.Mark(), path));
}

void YamlSection::fail(const std::string& key, const std::string& what) const {
  const YAML::Node value = node_[key];
  fail_at(value.IsDefined() ? value : node_, key, what);
}

bool YamlSection::has(const std::string& key) const { return node_[key].IsDefined(); }

YAML::Node YamlSection::require(const std::string& key) {
  used_.insert(key);
  if (suspect_ && suspect_->present == key) throw_missing(false);  // a real key after all
  YAML::Node value = node_[key];
  if (value.IsDefined() && !value.IsNull()) return value;
  if (suspect_) throw_missing(false);
  // A key missing next to one spelt almost like it may be a typo, or a key the reader asks for
  // later (k_i missing beside k_a). Which it is shows when the reader is done: until then the
  // near key stands in, and finish() (or the reader asking for it) throws the missing key.
  for (const auto& entry : node_) {
    const std::string present = entry.first.Scalar();
    if (present != key && edit_distance(present, key) <= 2 && !used_.contains(present)) {
      suspect_ = Suspect{.missing = key, .present = present};
      return entry.second;
    }
  }
  fail_at(node_, key, "missing key");
}

void YamlSection::throw_missing(bool typo) const {
  const YAML::Node near_key = [&] {
    for (const auto& entry : node_)
      if (entry.first.Scalar() == suspect_->present) return entry.first;
    return node_;
  }();
  fail_at(typo ? near_key : node_, suspect_->missing,
          typo ? "missing key (is '" + suspect_->present + "' a typo?)" : std::string("missing key"));
}

double YamlSection::number(const std::string& key, NumberRule rule) {
  const YAML::Node value = require(key);
  double result = 0.0;
  if (!value.IsScalar() || !YAML::convert<double>::decode(value, result))
    fail_at(value, key, std::string("expected ") + yaml_rule_text(rule) + ", got " + scalar_text(value));
  if (!keeps(rule, result))
    fail_at(value, key, std::string("expected ") + yaml_rule_text(rule) + ", got " + value.Scalar());
  return result;
}

std::optional<double> YamlSection::optional_number(const std::string& key, NumberRule rule) {
  allow(key);
  if (!has(key)) return std::nullopt;
  return number(key, rule);
}

int YamlSection::integer(const std::string& key) {
  const YAML::Node value = require(key);
  int result = 0;
  if (!value.IsScalar() || !YAML::convert<int>::decode(value, result))
    fail_at(value, key, "expected a whole number, got " + scalar_text(value));
  return result;
}

std::string YamlSection::text(const std::string& key) {
  const YAML::Node value = require(key);
  if (!value.IsScalar()) fail_at(value, key, "expected text, got " + scalar_text(value));
  return value.Scalar();
}

std::vector<double> YamlSection::numbers(const std::string& key, std::size_t size) {
  const YAML::Node value = require(key);
  if (!value.IsSequence() || value.size() != size)
    fail_at(value, key, "expected a list of " + std::to_string(size) + " numbers");
  std::vector<double> result(size);
  for (std::size_t i = 0; i < size; ++i) {
    const YAML::Node item = value[i];
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, result[i]) || !std::isfinite(result[i]))
      fail_at(item, key, "expected finite numbers, got " + scalar_text(item));
  }
  return result;
}

std::vector<double> YamlSection::number_list(const std::string& key) {
  const YAML::Node value = require(key);
  if (!value.IsSequence() || value.size() == 0) fail_at(value, key, "expected a list of one or more numbers");
  return numbers(key, value.size());
}

std::vector<std::vector<double>> YamlSection::number_lists(const std::string& key) {
  const YAML::Node value = require(key);
  if (!value.IsSequence() || value.size() == 0) fail_at(value, key, "expected a list of lists of numbers");
  std::vector<std::vector<double>> result;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const YAML::Node row = value[i];
    if (!row.IsSequence() || row.size() == 0)
      fail_at(row, key, "item " + std::to_string(i + 1) + ": expected a list of one or more numbers, got " + scalar_text(row));
    std::vector<double>& numbers = result.emplace_back(row.size());
    for (std::size_t j = 0; j < row.size(); ++j)
      if (!row[j].IsScalar() || !YAML::convert<double>::decode(row[j], numbers[j]) || !std::isfinite(numbers[j]))
        fail_at(row[j], key, "expected finite numbers, got " + scalar_text(row[j]));
  }
  return result;
}

YamlSection YamlSection::section(const std::string& key) {
  const YAML::Node value = require(key);
  // A whole section under a near name ("motr:") is a typo: its reader's errors would hide it.
  if (suspect_ && suspect_->missing == key) throw_missing(true);
  if (!value.IsMap()) fail_at(value, key, "expected a mapping, got " + scalar_text(value));
  return YamlSection(value, key_path(key), source_);
}

std::optional<YamlSection> YamlSection::optional_section(const std::string& key) {
  allow(key);
  if (!has(key)) return std::nullopt;
  return section(key);
}

std::vector<YamlSection> YamlSection::sections(const std::string& key) {
  const YAML::Node value = require(key);
  if (suspect_ && suspect_->missing == key) throw_missing(true);
  if (!value.IsSequence()) fail_at(value, key, "expected a list, got " + scalar_text(value));
  std::vector<YamlSection> result;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const YAML::Node item = value[i];
    const std::string item_key = key + "[" + std::to_string(i) + "]";
    if (!item.IsMap()) fail_at(item, item_key, "expected a mapping, got " + scalar_text(item));
    result.push_back(YamlSection(item, key_path(item_key), source_));
  }
  return result;
}

void YamlSection::allow(const std::string& key) const {
  if (suspect_ && suspect_->present == key) throw_missing(false);
  used_.insert(key);
}

void YamlSection::finish_ignoring_the_rest() const {
  if (suspect_) throw_missing(true);
}

void YamlSection::finish() const {
  if (suspect_) throw_missing(true);
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (used_.contains(key)) continue;
    std::string expected;
    for (const std::string& known : used_) expected += (expected.empty() ? "" : ", ") + known;
    fail_at(entry.first, key, "unknown key (expected one of: " + expected + ")");
  }
}

}  // namespace fsmc::io
