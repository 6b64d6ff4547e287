#include "csv_table.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/parse_number.hpp"
#include "fsmc/core/word_list.hpp"
#include "csv_fields.hpp"
#include "trimmed.hpp"

namespace fsmc::io::detail {

// Named, not only unnamed: the unity build joins this file with the other readers, whose own
// helpers (lines_of among them) live in their unnamed namespaces.
namespace table_reading {
namespace {

//! The delimiter of a file, from its header: a comma, else a semicolon, else a tab, else blanks
//! (' ': runs of spaces and tabs).
char delimiter_of(std::string_view header) {
  for (const char c : {',', ';', '\t'})
    if (header.find(c) != std::string_view::npos) return c;
  return ' ';
}

//! A number in C syntax, a leading '+' allowed ("+0.5", as spreadsheets export signed columns);
//! with a semicolon delimiter also with a decimal comma ("0,25").
bool cell_number(std::string_view field, char delimiter, double& value) {
  std::optional<double> number = to_number(field);
  if (!number && delimiter == ';' && field.find(',') != std::string_view::npos &&
      field.find('.') == std::string_view::npos) {
    std::string dotted(field);
    dotted[dotted.find(',')] = '.';
    number = to_number(dotted);
  }
  if (number) value = *number;
  return number.has_value();
}

//! A column asked for and where it was found.
struct Column {
  TableColumn spec;
  std::size_t field = 0;  //!< 0-based, once found
};

//! One line of the text: its number, what precedes a '#' comment, and the text of a line that is
//! nothing but a comment (after its '#', '%' or '//').
struct TextLine {
  std::size_t number = 0;
  std::string_view content;
  std::string_view comment;
};

//! The lines of `text`, which end at \n, \r\n or a lone \r (the old Macintosh convention some
//! loggers keep); a UTF-8 byte order mark, as some spreadsheets write, is not part of the first.
std::vector<TextLine> lines_of(std::string_view text) {
  std::vector<TextLine> lines;
  std::size_t start = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  for (std::size_t number = 1; start <= text.size(); ++number) {
    const auto end = text.find_first_of("\r\n", start);
    const std::string_view line = text.substr(start, (end == std::string_view::npos ? text.size() : end) - start);
    start = end == std::string_view::npos ? text.size() + 1 : end + (text.substr(end, 2) == "\r\n" ? 2 : 1);
    TextLine l{.number = number, .content = line.substr(0, line.find('#'))};
    const std::string_view bare = detail::trimmed(line);
    if (bare.substr(0, 1) == "%" || bare.substr(0, 2) == "//") {
      l.content = {};
      l.comment = detail::trimmed(bare.substr(bare.front() == '%' ? 1 : 2));
    } else if (detail::trimmed(l.content).empty() && bare.substr(0, 1) == "#") {
      l.comment = detail::trimmed(bare.substr(1));
    }
    lines.push_back(l);
  }
  return lines;
}

//! Finds each named column's field in `header`; what is wrong otherwise (empty: nothing).
std::string match_columns(std::span<const std::string_view> header, std::vector<Column>& columns, const ColumnHints& hints) {
  for (Column& c : columns) {
    if (c.spec.number) continue;
    std::optional<std::size_t> found;
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] != c.spec.names[0] && header[i] != c.spec.names[1]) continue;
      if (found)
        return "header: column '" + c.spec.names[0] + "' appears twice (fields " + std::to_string(*found + 1) +
               " and " + std::to_string(i + 1) + ")";
      found = i;
    }
    if (!found) {
      std::string present;
      for (std::size_t i = 0; i < std::min<std::size_t>(header.size(), 8); ++i)
        present += (present.empty() ? "" : ", ") + quoted_excerpt(header[i]);
      if (header.size() > 8) present += " and " + std::to_string(header.size() - 8) + " more";
      return "header: missing column '" + c.spec.names[0] +
             (c.spec.mapped.empty() ? "' (or '" + c.spec.names[1] + "')" : "'") + "; the header names: " + present +
             (c.spec.mapped.empty() ? " (" + hints.option + " " + hints.by_name + " maps other names, " + hints.by_number + " numbers them)" : "");
    }
    c.field = *found;
  }
  return {};
}

bool all_numbers(std::span<const std::string_view> fields, char delimiter) {
  double ignored = 0.0;
  return std::all_of(fields.begin(), fields.end(), [&](std::string_view f) { return cell_number(f, delimiter, ignored); });
}

//! Where the columns stand, from the first line that is not a comment.
struct Header {
  std::size_t fields = 0;
  std::size_t line = 0;            //!< the header's line (a comment line, for a header written as one)
  char delimiter = ',';
  bool first_line_is_data = false;  //!< no header line: the first line is the first sample
};

using Fail = std::function<void(std::size_t, const std::string&)>;

//! The header: the first line naming the columns; or, when that line holds only numbers, the
//! comment line just above it (as loggers write "# t u y"), or none when every column is given by
//! its number.
Header read_header(const TextLine& line, const std::optional<TextLine>& comment, std::vector<Column>& columns,
                   const ColumnHints& hints, const Fail& fail) {
  Header h{.line = line.number, .delimiter = delimiter_of(line.content)};
  const std::vector<std::string_view> fields = detail::split_fields(line.content, h.delimiter);
  h.fields = fields.size();
  h.first_line_is_data = all_numbers(fields, h.delimiter);
  for (Column& c : columns)
    if (c.spec.number) {
      if (*c.spec.number > fields.size())
        fail(line.number, hints.option + " " + std::to_string(*c.spec.number) + "=" + c.spec.role +
                              ": the line has " + std::to_string(fields.size()) + " fields");
      c.field = *c.spec.number - 1;
    }
  const bool by_number = std::all_of(columns.begin(), columns.end(), [](const Column& c) { return c.spec.number.has_value(); });
  if (by_number) return h;
  if (!h.first_line_is_data) {
    if (const std::string wrong = match_columns(fields, columns, hints); !wrong.empty()) fail(line.number, wrong);
    return h;
  }
  if (comment) {
    const std::vector<std::string_view> names = detail::split_fields(comment->comment, delimiter_of(comment->comment));
    if (names.size() == fields.size() && match_columns(names, columns, hints).empty()) {
      h.line = comment->number;
      return h;
    }
  }
  fail(line.number, "no header: this first line holds numbers only; name the columns in a header line (or the "
                    "comment line above the numbers), or by number (" + hints.option + " " + hints.by_number + ")");
  return h;
}

}  // namespace
}  // namespace table_reading

std::string column_text(const TableColumn& c, std::size_t field) {
  return "column '" + c.role + "' (field " + std::to_string(field + 1) + (c.mapped.empty() ? "" : ", '" + c.mapped + "'") + ")";
}

Table read_table(std::string_view text, const std::string& source, std::vector<TableColumn> specs, const ColumnHints& hints) {
  using namespace table_reading;
  const Fail fail = [&source](std::size_t line, const std::string& what) {
    throw InputError(source + ":" + std::to_string(line) + ": " + what);
  };
  std::vector<Column> columns;
  for (TableColumn& spec : specs) {
    if (!spec.mapped.empty()) spec.names = {spec.mapped, spec.mapped};
    columns.push_back({std::move(spec)});
  }
  Table table;
  table.values.resize(columns.size());
  std::optional<Header> header;
  std::optional<TextLine> last_comment;
  std::size_t last_line = 0;
  for (const TextLine& line : lines_of(text)) {
    last_line = line.number;
    if (trimmed(line.content).empty()) {
      if (!line.comment.empty()) last_comment = line;
      continue;
    }
    if (!header) {
      header = read_header(line, last_comment, columns, hints, fail);
      if (!header->first_line_is_data) continue;
    }
    const std::vector<std::string_view> fields = split_fields(line.content, header->delimiter);
    if (fields.size() != header->fields)
      fail(line.number, "expected " + std::to_string(header->fields) + " fields as in the header (line " +
                            std::to_string(header->line) + "), got " + std::to_string(fields.size()));
    for (std::size_t j = 0; j < columns.size(); ++j) {
      const Column& c = columns[j];
      const std::string_view field = fields[c.field];
      double value = 0.0;
      if (!cell_number(field, header->delimiter, value))
        fail(line.number, column_text(c.spec, c.field) + ": expected a number, got '" + quoted_excerpt(field) + "'");
      if (!std::isfinite(value) || !std::isfinite(value * c.spec.scale))
        fail(line.number, column_text(c.spec, c.field) + ": expected a finite number, got '" + quoted_excerpt(field) + "'");
      table.values[j].push_back(value * c.spec.scale);
    }
    table.line_of_row.push_back(line.number);
  }
  if (!header) {
    std::string roles;
    for (std::size_t j = 0; j < columns.size(); ++j)
      roles += (j == 0 ? "" : j + 1 == columns.size() ? " and " : ", ") + columns[j].spec.role;
    fail(last_line, "no header: expected a line naming the columns " + roles);
  }
  table.header_line = header->line;
  for (const Column& c : columns) table.fields.push_back(c.field);
  return table;
}

}  // namespace fsmc::io::detail
