#include "fsmc/io/record_csv.hpp"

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

//! A cell of the user's, as a message quotes it: cut to a readable length (a CSV with one
//! endless line, or a cell of a megabyte, must not make a megabyte of message).
std::string echoed(std::string_view text) {
  constexpr std::size_t longest = 40;
  return text.size() <= longest ? std::string(text) : std::string(text.substr(0, longest - 3)) + "...";
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

//! The delimiter of a file, from its header: a comma, else a semicolon, else a tab, else blanks
//! (' ': runs of spaces and tabs).
char delimiter_of(std::string_view header) {
  for (const char c : {',', ';', '\t'})
    if (header.find(c) != std::string_view::npos) return c;
  return ' ';
}

//! The fields of a line, each trimmed; a field in double quotes (as spreadsheets write headers,
//! RFC 4180) is its inside, which may hold the delimiter (a doubled quote inside stays two:
//! neither our column names nor numbers hold one). Text after a closing quote keeps the field as
//! written, so that the message shows it. With blanks as the delimiter, a run of them is one.
std::vector<std::string_view> split(std::string_view line, char delimiter) {
  constexpr auto npos = std::string_view::npos;
  std::vector<std::string_view> fields;
  if (delimiter == ' ') {
    std::size_t from = line.find_first_not_of(" \t\r");
    while (from != npos) {
      const std::size_t end = line.find_first_of(" \t\r", from);
      fields.push_back(line.substr(from, end == npos ? npos : end - from));
      from = end == npos ? npos : line.find_first_not_of(" \t\r", end);
    }
    return fields;
  }
  std::size_t from = 0;
  while (true) {
    std::size_t end = line.find(delimiter, from);
    std::string_view field = trim(line.substr(from, end - from));
    if (!field.empty() && field.front() == '"') {
      const std::size_t open = static_cast<std::size_t>(field.data() - line.data());
      std::size_t close = open + 1;
      while ((close = line.find('"', close)) != npos && close + 1 < line.size() && line[close + 1] == '"') close += 2;
      if (close != npos) {
        end = line.find(delimiter, close);
        const bool clean = trim(line.substr(close + 1, end - close - 1)).empty();
        field = clean ? line.substr(open + 1, close - open - 1) : trim(line.substr(from, end - from));
      }
    }
    fields.push_back(field);
    if (end == npos) return fields;
    from = end + 1;
  }
}

//! A number in C syntax; with a semicolon delimiter also with a decimal comma ("0,25").
bool parse_number(std::string_view field, char delimiter, double& value) {
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (!field.empty() && error == std::errc() && end == field.data() + field.size()) return true;
  if (delimiter != ';' || field.find(',') == std::string_view::npos || field.find('.') != std::string_view::npos)
    return false;
  std::string dotted(field);
  dotted[dotted.find(',')] = '.';
  const auto [end2, error2] = std::from_chars(dotted.data(), dotted.data() + dotted.size(), value);
  return error2 == std::errc() && end2 == dotted.data() + dotted.size();
}

struct Column {
  RecordColumn column;
  std::array<std::string_view, 2> names;  //!< accepted header names
  std::size_t field = 0;                  //!< 0-based, once found
  std::string mapped;                     //!< the user's name for it (--columns), if any
  double scale = 1.0;                     //!< SI per unit
};

std::string column_text(const Column& c) {
  return "column '" + std::string(to_string(c.column)) + "' (field " + std::to_string(c.field + 1) +
         (c.mapped.empty() ? "" : ", '" + c.mapped + "'") + ")";
}

//! "key=value" items of a comma-separated list, each trimmed.
std::vector<std::pair<std::string_view, std::string_view>> key_values(std::string_view text, const std::string& field) {
  std::vector<std::pair<std::string_view, std::string_view>> items;
  for (const std::string_view item : split(text, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string_view::npos || trim(item.substr(0, eq)).empty() || trim(item.substr(eq + 1)).empty())
      throw InputError(field + ": expected key=value items separated by commas, got '" + std::string(item) + "'");
    items.emplace_back(trim(item.substr(0, eq)), trim(item.substr(eq + 1)));
  }
  return items;
}

//! counts per revolution of "counts:N" or "counts:N/s"; 0 when `unit` is not of that form.
double counts_per_revolution(std::string_view unit, bool speed) {
  constexpr std::string_view prefix = "counts:";
  if (unit.substr(0, prefix.size()) != prefix) return 0.0;
  std::string_view number = unit.substr(prefix.size());
  if (speed) {
    if (number.size() < 2 || number.substr(number.size() - 2) != "/s") return 0.0;
    number.remove_suffix(2);
  }
  double n = 0.0;
  const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), n);
  return error == std::errc() && end == number.data() + number.size() && n > 0.0 && std::isfinite(n) ? n : 0.0;
}

}  // namespace

void parse_record_columns(std::string_view text, RecordFormat& format, const std::string& field) {
  for (const auto& [key, name] : key_values(text, field)) {
    if (key == "t")
      format.t_column = name;
    else if (key == "u")
      format.u_column = name;
    else if (key == "y")
      format.y_column = name;
    else
      throw InputError(field + ": unknown column '" + std::string(key) + "' (expected t, u or y)");
  }
}

void parse_record_units(std::string_view text, RecordFormat& format, const std::string& field) {
  constexpr double pi = 3.14159265358979323846;
  for (const auto& [key, unit] : key_values(text, field)) {
    if (key == "t") {
      if (unit == "s")
        format.seconds_per_t = 1.0;
      else if (unit == "ms")
        format.seconds_per_t = 1e-3;
      else if (unit == "us" || unit == "\xC2\xB5s")
        format.seconds_per_t = 1e-6;
      else
        throw InputError(field + ": t: expected s, ms or us, got '" + std::string(unit) + "'");
      format.t_unit = unit;
    } else if (key == "u") {
      if (unit == "V")
        format.volts_per_u = 1.0;
      else if (unit == "mV")
        format.volts_per_u = 1e-3;
      else
        throw InputError(field + ": u: expected V or mV, got '" + std::string(unit) + "'");
      format.u_unit = unit;
    } else if (key == "y") {
      const std::array<std::pair<std::string_view, double>, 4> angles = {
          std::pair{"rad", 1.0}, std::pair{"deg", pi / 180.0}, std::pair{"rev", 2.0 * pi}, std::pair{"", 0.0}};
      const std::array<std::pair<std::string_view, double>, 4> speeds = {
          std::pair{"rad/s", 1.0}, std::pair{"deg/s", pi / 180.0}, std::pair{"rpm", pi / 30.0},
          std::pair{"rev/s", 2.0 * pi}};
      double scale = 0.0;
      OutputKind kind = OutputKind::angle;
      for (const auto& [name, value] : angles)
        if (!name.empty() && unit == name) scale = value;
      for (const auto& [name, value] : speeds)
        if (unit == name) scale = value, kind = OutputKind::speed;
      if (const double n = counts_per_revolution(unit, false); n > 0.0) scale = 2.0 * pi / n;
      if (const double n = counts_per_revolution(unit, true); n > 0.0) scale = 2.0 * pi / n, kind = OutputKind::speed;
      if (scale == 0.0)
        throw InputError(field +
                         ": y: expected an angle (rad, deg, rev, counts:N) or a speed (rad/s, deg/s, rpm, "
                         "rev/s, counts:N/s), got '" +
                         std::string(unit) + "'");
      format.si_per_y = scale;
      format.output = kind;
      format.y_unit = unit;
      format.y_unit_given = true;
    } else {
      throw InputError(field + ": unknown column '" + std::string(key) + "' (expected t, u or y)");
    }
  }
}

SampledRecord parse_record_csv(const std::string& text, const std::string& source, const RecordFormat& format) {
  auto fail = [&source](std::size_t line, const std::string& what) -> void {
    throw InputError(source + ":" + std::to_string(line) + ": " + what);
  };
  std::array<Column, 3> columns = {Column{RecordColumn::t, {"t", "t_s"}, 0, format.t_column, format.seconds_per_t},
                                   Column{RecordColumn::u, {"u", "u_v"}, 0, format.u_column, format.volts_per_u},
                                   Column{RecordColumn::y, {"y", "y_rad"}, 0, format.y_column, format.si_per_y}};
  for (Column& c : columns)
    if (!c.mapped.empty()) c.names = {c.mapped, c.mapped};
  SampledRecord data;
  std::vector<std::size_t> line_of_row;  // the file line of each sample, for the messages
  std::size_t header_fields = 0, header_line = 0, line_number = 0;
  bool have_header = false;
  char delimiter = ',';

  // A UTF-8 byte order mark, as some spreadsheets write, is not part of the first column's name.
  std::size_t start = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  while (start <= text.size()) {
    // A line ends at \n, \r\n or a lone \r (the old Macintosh convention some loggers keep).
    const auto end = text.find_first_of("\r\n", start);
    std::string_view line(text.data() + start, (end == std::string::npos ? text.size() : end) - start);
    start = end == std::string::npos ? text.size() + 1 : end + (text.compare(end, 2, "\r\n") == 0 ? 2 : 1);
    ++line_number;
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    if (trim(line).empty() || trim(line).front() == '%' || trim(line).substr(0, 2) == "//") continue;
    if (!have_header) delimiter = delimiter_of(line);
    const std::vector<std::string_view> fields = split(line, delimiter);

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
          for (std::size_t i = 0; i < std::min<std::size_t>(fields.size(), 8); ++i)
            present += (present.empty() ? "" : ", ") + echoed(fields[i]);
          if (fields.size() > 8) present += " and " + std::to_string(fields.size() - 8) + " more";
          fail(line_number, "header: missing column '" + std::string(c.names[0]) +
                                (c.mapped.empty() ? "' (or '" + std::string(c.names[1]) + "')" : "'") +
                                "; the header names: " + present +
                                (c.mapped.empty() ? " (--columns t=NAME,u=NAME,y=NAME maps other names)" : ""));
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
      if (!parse_number(field, delimiter, value))
        fail(line_number, column_text(c) + ": expected a number, got '" + echoed(field) + "'");
      if (!std::isfinite(value) || !std::isfinite(value * c.scale))
        fail(line_number, column_text(c) + ": expected a finite number, got '" + echoed(field) + "'");
      (c.column == RecordColumn::t ? data.t : c.column == RecordColumn::u ? data.u : data.y).push_back(value * c.scale);
    }
    line_of_row.push_back(line_number);
  }
  if (!have_header) fail(line_number, "no header: expected a line naming the columns t, u and y");

  if (const auto issue = find_issue(data)) {
    const std::size_t line =
        line_of_row.empty() ? header_line : line_of_row[std::min(issue->index, line_of_row.size() - 1)];
    if (!issue->column) fail(line, issue->what);
    for (const Column& c : columns)
      if (c.column == *issue->column) fail(line, column_text(c) + ": " + issue->what);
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
