#include "fsmc/io/record_csv.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <functional>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/parse_number.hpp"
#include "fsmc/core/word_list.hpp"
#include "fsmc/io/results.hpp"
#include "fsmc/io/text_file.hpp"
#include "csv_fields.hpp"
#include "trimmed.hpp"

namespace fsmc::io {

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

struct Column {
  RecordColumn column;
  std::array<std::string_view, 2> names;  //!< accepted header names
  std::size_t field = 0;                  //!< 0-based, once found
  std::string mapped;                     //!< the user's name for it (--columns), if any
  double scale = 1.0;                     //!< SI per unit
  std::optional<std::size_t> number;      //!< 1-based field number given by --columns (no header needed)
};

std::string column_text(const Column& c) {
  return "column '" + std::string(to_string(c.column)) + "' (field " + std::to_string(c.field + 1) +
         (c.mapped.empty() ? "" : ", '" + c.mapped + "'") + ")";
}

}  // namespace

namespace {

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

//! The columns a record needs: t and y, and u unless it is a constant.
std::vector<Column> columns_of(const RecordFormat& format) {
  std::vector<Column> columns = {Column{RecordColumn::t, {"t", "t_s"}, 0, format.t_column, format.seconds_per_t, format.t_field}};
  if (!format.input_constant_v)
    columns.push_back(Column{RecordColumn::u, {"u", "u_v"}, 0, format.u_column, format.volts_per_u, format.u_field});
  columns.push_back(Column{RecordColumn::y, {"y", "y_rad"}, 0, format.y_column, format.si_per_y, format.y_field});
  for (Column& c : columns)
    if (!c.mapped.empty()) c.names = {c.mapped, c.mapped};
  return columns;
}

//! Finds each named column's field in `header`; what is wrong otherwise (empty: nothing).
std::string match_columns(std::span<const std::string_view> header, std::vector<Column>& columns) {
  for (Column& c : columns) {
    if (c.number) continue;
    std::optional<std::size_t> found;
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] != c.names[0] && header[i] != c.names[1]) continue;
      if (found)
        return "header: column '" + std::string(c.names[0]) + "' appears twice (fields " + std::to_string(*found + 1) +
               " and " + std::to_string(i + 1) + ")";
      found = i;
    }
    if (!found) {
      std::string present;
      for (std::size_t i = 0; i < std::min<std::size_t>(header.size(), 8); ++i)
        present += (present.empty() ? "" : ", ") + quoted_excerpt(header[i]);
      if (header.size() > 8) present += " and " + std::to_string(header.size() - 8) + " more";
      return "header: missing column '" + std::string(c.names[0]) +
             (c.mapped.empty() ? "' (or '" + std::string(c.names[1]) + "')" : "'") + "; the header names: " + present +
             (c.mapped.empty() ? " (--columns t=NAME,u=NAME,y=NAME maps other names, 1=t,2=u,3=y numbers them)" : "");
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
                   const Fail& fail) {
  Header h{.line = line.number, .delimiter = delimiter_of(line.content)};
  const std::vector<std::string_view> fields = detail::split_fields(line.content, h.delimiter);
  h.fields = fields.size();
  h.first_line_is_data = all_numbers(fields, h.delimiter);
  for (Column& c : columns)
    if (c.number) {
      if (*c.number > fields.size())
        fail(line.number, "--columns " + std::to_string(*c.number) + "=" + std::string(to_string(c.column)) +
                              ": the line has " + std::to_string(fields.size()) + " fields");
      c.field = *c.number - 1;
    }
  const bool by_number = std::all_of(columns.begin(), columns.end(), [](const Column& c) { return c.number.has_value(); });
  if (by_number) return h;
  if (!h.first_line_is_data) {
    if (const std::string wrong = match_columns(fields, columns); !wrong.empty()) fail(line.number, wrong);
    return h;
  }
  if (comment) {
    const std::vector<std::string_view> names = detail::split_fields(comment->comment, delimiter_of(comment->comment));
    if (names.size() == fields.size() && match_columns(names, columns).empty()) {
      h.line = comment->number;
      return h;
    }
  }
  fail(line.number, "no header: this first line holds numbers only; name the columns in a header line (or the "
                    "comment line above the numbers), or by number (--columns 1=t,2=u,3=y)");
  return h;
}

}  // namespace

SampledRecord parse_record_csv(const std::string& text, const std::string& source, const RecordFormat& format) {
  const Fail fail = [&source](std::size_t line, const std::string& what) {
    throw InputError(source + ":" + std::to_string(line) + ": " + what);
  };
  std::vector<Column> columns = columns_of(format);
  SampledRecord data;
  std::vector<std::size_t> line_of_row;  // the file line of each sample, for the messages
  std::optional<Header> header;
  std::optional<TextLine> last_comment;
  std::size_t last_line = 0;
  for (const TextLine& line : lines_of(text)) {
    last_line = line.number;
    if (detail::trimmed(line.content).empty()) {
      if (!line.comment.empty()) last_comment = line;
      continue;
    }
    if (!header) {
      header = read_header(line, last_comment, columns, fail);
      if (!header->first_line_is_data) continue;
    }
    const std::vector<std::string_view> fields = detail::split_fields(line.content, header->delimiter);
    if (fields.size() != header->fields)
      fail(line.number, "expected " + std::to_string(header->fields) + " fields as in the header (line " +
                            std::to_string(header->line) + "), got " + std::to_string(fields.size()));
    for (const Column& c : columns) {
      const std::string_view field = fields[c.field];
      double value = 0.0;
      if (!cell_number(field, header->delimiter, value))
        fail(line.number, column_text(c) + ": expected a number, got '" + quoted_excerpt(field) + "'");
      if (!std::isfinite(value) || !std::isfinite(value * c.scale))
        fail(line.number, column_text(c) + ": expected a finite number, got '" + quoted_excerpt(field) + "'");
      (c.column == RecordColumn::t ? data.t : c.column == RecordColumn::u ? data.u : data.y).push_back(value * c.scale);
    }
    line_of_row.push_back(line.number);
  }
  if (!header) fail(last_line, "no header: expected a line naming the columns t, u and y");
  if (format.input_constant_v) data.u.assign(data.t.size(), *format.input_constant_v);

  if (const auto issue = find_issue(data)) {
    const std::size_t line =
        line_of_row.empty() ? header->line : line_of_row[std::min(issue->index, line_of_row.size() - 1)];
    if (!issue->column) fail(line, issue->what);
    for (const Column& c : columns)
      if (c.column == *issue->column) fail(line, column_text(c) + ": " + issue->what);
    fail(line, "--input-constant: " + issue->what);  // the input the user gave as a constant
  }
  return data;
}

SampledRecord load_record_csv(const std::string& file, const RecordFormat& format) {
  return parse_record_csv(read_text_file(file), file, format);
}

std::string record_to_csv(const SampledRecord& data, const std::string& comment) {
  std::string csv;
  csv.reserve(64 * data.size() + comment.size() + 32);
  std::size_t start = 0;
  while (!comment.empty() && start <= comment.size()) {
    const auto end = comment.find('\n', start);
    csv += "# " + comment.substr(start, end == std::string::npos ? std::string::npos : end - start) + "\n";
    if (end == std::string::npos) break;
    start = end + 1;
  }
  csv += "t_s,u_v,y_rad\n";
  for (std::size_t k = 0; k < data.size(); ++k) {
    csv += format_number(data.t[k]);
    csv += ',';
    csv += format_number(data.u[k]);
    csv += ',';
    csv += format_number(data.y[k]);
    csv += '\n';
  }
  return csv;
}

}  // namespace fsmc::io
