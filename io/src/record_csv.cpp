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
#include "csv_table.hpp"

namespace fsmc::io {

namespace {

//! The columns a record needs: t and y, and u unless it is a constant.
std::vector<detail::TableColumn> columns_of(const RecordFormat& format) {
  std::vector<detail::TableColumn> columns = {{"t", {"t", "t_s"}, format.t_column, format.t_field, format.seconds_per_t}};
  if (!format.input_constant_v) columns.push_back({"u", {"u", "u_v"}, format.u_column, format.u_field, format.volts_per_u});
  columns.push_back({"y", {"y", "y_rad"}, format.y_column, format.y_field, format.si_per_y});
  return columns;
}

}  // namespace

SampledRecord parse_record_csv(const std::string& text, const std::string& source, const RecordFormat& format) {
  const std::vector<detail::TableColumn> columns = columns_of(format);
  const detail::Table table = detail::read_table(text, source, columns, {"t=NAME,u=NAME,y=NAME", "1=t,2=u,3=y"});
  SampledRecord data;
  data.t = table.values.front();
  data.y = table.values.back();
  if (format.input_constant_v) data.u.assign(data.t.size(), *format.input_constant_v);
  else data.u = table.values[1];

  if (const auto issue = find_issue(data)) {
    const auto& rows = table.line_of_row;
    const std::size_t line = rows.empty() ? table.header_line : rows[std::min(issue->index, rows.size() - 1)];
    const auto fail = [&](const std::string& what) { throw InputError(source + ":" + std::to_string(line) + ": " + what); };
    if (!issue->column) fail(issue->what);
    for (std::size_t j = 0; j < columns.size(); ++j)
      if (columns[j].role == to_string(*issue->column)) fail(detail::column_text(columns[j], table.fields[j]) + ": " + issue->what);
    fail("--input-constant: " + issue->what);  // the input the user gave as a constant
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
