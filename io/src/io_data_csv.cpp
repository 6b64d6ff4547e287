#include "fsmc/io/io_data_csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/io/results.hpp"
#include "fsmc/io/text_file.hpp"

namespace fsmc::io {

namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

//! The fields of a line, each trimmed; a field in double quotes (as spreadsheets write headers,
//! RFC 4180) is its inside, which may hold commas (a doubled quote inside stays two: neither our
//! column names nor numbers hold one). Text after a closing quote keeps the field as written, so
//! that the message shows it.
std::vector<std::string_view> split(std::string_view line) {
  constexpr auto npos = std::string_view::npos;
  std::vector<std::string_view> fields;
  std::size_t from = 0;
  while (true) {
    std::size_t end = line.find(',', from);
    std::string_view field = trim(line.substr(from, end - from));
    if (!field.empty() && field.front() == '"') {
      const std::size_t open = static_cast<std::size_t>(field.data() - line.data());
      std::size_t close = open + 1;
      while ((close = line.find('"', close)) != npos && close + 1 < line.size() && line[close + 1] == '"') close += 2;
      if (close != npos) {
        end = line.find(',', close);
        const bool clean = trim(line.substr(close + 1, end - close - 1)).empty();
        field = clean ? line.substr(open + 1, close - open - 1) : trim(line.substr(from, end - from));
      }
    }
    fields.push_back(field);
    if (end == npos) return fields;
    from = end + 1;
  }
}

struct Column {
  IoColumn column;
  std::array<std::string_view, 2> names;  //!< accepted header names
  std::size_t field = 0;                  //!< 0-based, once found
};

std::string column_text(const Column& c) {
  return "column '" + std::string(to_string(c.column)) + "' (field " + std::to_string(c.field + 1) + ")";
}

}  // namespace

IoData parse_io_data_csv(const std::string& text, const std::string& source) {
  auto fail = [&source](std::size_t line, const std::string& what) -> void {
    throw InputError(source + ":" + std::to_string(line) + ": " + what);
  };
  std::array<Column, 3> columns = {Column{IoColumn::t, {"t", "t_s"}}, Column{IoColumn::u, {"u", "u_v"}},
                                   Column{IoColumn::y, {"y", "y_rad"}}};
  IoData data;
  std::vector<std::size_t> line_of_row;  // the file line of each sample, for the messages
  std::size_t header_fields = 0, header_line = 0, line_number = 0;
  bool have_header = false;

  // A UTF-8 byte order mark, as some spreadsheets write, is not part of the first column's name.
  std::size_t start = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  while (start <= text.size()) {
    const auto end = text.find('\n', start);
    std::string_view line(text.data() + start, (end == std::string::npos ? text.size() : end) - start);
    start = end == std::string::npos ? text.size() + 1 : end + 1;
    ++line_number;
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    if (trim(line).empty()) continue;
    const std::vector<std::string_view> fields = split(line);

    if (!have_header) {
      have_header = true;
      header_line = line_number;
      header_fields = fields.size();
      for (Column& c : columns) {
        std::optional<std::size_t> found;
        for (std::size_t i = 0; i < fields.size(); ++i) {
          if (fields[i] != c.names[0] && fields[i] != c.names[1]) continue;
          if (found)
            fail(line_number, "header: column '" + std::string(c.names[0]) + "' appears twice (fields " +
                                  std::to_string(*found + 1) + " and " + std::to_string(i + 1) + ")");
          found = i;
        }
        if (!found) {
          std::string present;
          for (const auto f : fields) present += (present.empty() ? "" : ", ") + std::string(f);
          fail(line_number, "header: missing column '" + std::string(c.names[0]) + "' (or '" + std::string(c.names[1]) +
                                "'); the header names: " + present);
        }
        c.field = *found;
      }
      continue;
    }

    if (fields.size() != header_fields)
      fail(line_number, "expected " + std::to_string(header_fields) + " fields as in the header (line " +
                            std::to_string(header_line) + "), got " + std::to_string(fields.size()));
    for (const Column& c : columns) {
      const std::string_view field = fields[c.field];
      double value = 0.0;
      const auto [end_of_number, error] = std::from_chars(field.data(), field.data() + field.size(), value);
      if (field.empty() || error != std::errc() || end_of_number != field.data() + field.size())
        fail(line_number, column_text(c) + ": expected a number, got '" + std::string(field) + "'");
      if (!std::isfinite(value))
        fail(line_number, column_text(c) + ": expected a finite number, got '" + std::string(field) + "'");
      (c.column == IoColumn::t ? data.t : c.column == IoColumn::u ? data.u : data.y).push_back(value);
    }
    line_of_row.push_back(line_number);
  }
  if (!have_header) fail(line_number, "no header: expected a line naming the columns t, u and y");

  if (const auto issue = find_issue(data)) {
    const std::size_t line = line_of_row.empty() ? header_line : line_of_row[std::min(issue->index, line_of_row.size() - 1)];
    if (!issue->column) fail(line, issue->what);
    for (const Column& c : columns)
      if (c.column == *issue->column) fail(line, column_text(c) + ": " + issue->what);
  }
  return data;
}

IoData load_io_data_csv(const std::string& file) { return parse_io_data_csv(read_text_file(file), file); }

std::string io_data_to_csv(const IoData& data, const std::string& comment) {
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
