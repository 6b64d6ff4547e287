#include "fsmc/io/reference_csv.hpp"

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/core/parse_number.hpp"
#include "fsmc/core/word_list.hpp"
#include "fsmc/io/text_file.hpp"
#include "csv_fields.hpp"
#include "csv_table.hpp"
#include "unit_words.hpp"

namespace fsmc::io {

namespace {

//! t, then the value columns: x and y of the end point, y for one axis, y1 .. yN for N.
std::vector<detail::TableColumn> reference_columns(std::size_t count, bool task_space) {
  std::vector<detail::TableColumn> columns{{"t", {"t", "t_s"}}};
  if (task_space) {
    columns.push_back({"x", {"x", "x_m"}});
    columns.push_back({"y", {"y", "y_m"}});
  } else if (count == 1) {
    columns.push_back({"y", {"y", "y1"}});
  } else {
    for (std::size_t i = 1; i <= count; ++i) {
      const std::string role = "y" + std::to_string(i);
      columns.push_back({role, {role, role}});
    }
  }
  return columns;
}

std::string roles_text(const std::vector<detail::TableColumn>& columns) {
  std::string text;
  for (std::size_t j = 0; j < columns.size(); ++j) text += (j == 0 ? "" : j + 1 == columns.size() ? " or " : ", ") + columns[j].role;
  return text;
}

//! The column `key` names: its role, or for `y` with several axes every value column.
std::vector<detail::TableColumn*> named(std::vector<detail::TableColumn>& columns, std::string_view key, bool task_space,
                                        const std::string& field) {
  std::vector<detail::TableColumn*> found;
  for (auto& c : columns)
    if (c.role == key) found.push_back(&c);
  if (found.empty() && key == "y" && !task_space)
    for (std::size_t j = 1; j < columns.size(); ++j) found.push_back(&columns[j]);
  if (found.empty())
    throw InputError(field + ": unknown column '" + quoted_excerpt(key) + "' (expected " + roles_text(columns) + ")", field);
  return found;
}

//! --columns: "role=NAME" or "N=role" items.
void apply_columns(std::vector<detail::TableColumn>& columns, std::string_view text, bool task_space, const std::string& field) {
  for (const detail::ColumnItem& item : detail::column_items(text, field)) {
    const std::vector<detail::TableColumn*> targets = named(columns, item.role, task_space, field);
    if (targets.size() != 1)
      throw InputError(field + ": '" + std::string(item.role) + "' stands for " + std::to_string(targets.size()) +
                           " columns; name each (y1=..., y2=...)", field);
    if (item.number) targets.front()->number = item.number;
    else targets.front()->mapped = item.name;
  }
}

//! --units: t in s, ms, us; a value column an angle (rad, deg, rev, counts:N) or a length (m,
//! mm, um); the end point a length only.
void apply_units(std::vector<detail::TableColumn>& columns, std::string_view text, bool task_space, const std::string& field) {
  for (const auto& [key, unit] : detail::key_values(text, field)) {
    if (key == "t") {
      const std::optional<double> seconds = detail::seconds_per(unit);
      if (!seconds) throw InputError(field + ": t: expected s, ms or us, got '" + quoted_excerpt(unit) + "'", field);
      columns.front().scale = *seconds;
      continue;
    }
    std::optional<double> scale = detail::metres_per(unit);
    if (!task_space && !scale) scale = detail::radians_per(unit);
    if (!scale)
      throw InputError(field + ": " + std::string(key) + ": expected " +
                           (task_space ? "a length (m, mm, um)" : "an angle (rad, deg, rev, counts:N) or a length (m, mm, um)") +
                           ", got '" + quoted_excerpt(unit) + "'",
                       field);
    for (detail::TableColumn* c : named(columns, key, task_space, field)) c->scale = *scale;
  }
}

}  // namespace

RecordedMotion parse_reference_csv(const std::string& text, const std::string& source, std::size_t count, bool task_space,
                                   const ReferenceRecordOptions& options) {
  std::vector<detail::TableColumn> columns = reference_columns(count, task_space);
  if (!options.columns.empty()) apply_columns(columns, options.columns, task_space, options.field_prefix + "columns");
  if (!options.units.empty()) apply_units(columns, options.units, task_space, options.field_prefix + "units");
  for (const auto& [value, name] : {std::pair{options.quantum, "quantum"}, std::pair{options.noise_rms, "noise_rms"}})
    if (!(value >= 0.0 && std::isfinite(value)))
      throw InputError(options.field_prefix + name + ": expected a finite number >= 0, got " + format_number(value),
                       options.field_prefix + name);
  std::string by_name, by_number;
  for (std::size_t j = 0; j < columns.size(); ++j) {
    by_name += (j ? "," : "") + columns[j].role + "=NAME";
    by_number += (j ? "," : "") + std::to_string(j + 1) + "=" + columns[j].role;
  }
  detail::Table table = detail::read_table(text, source, columns, {by_name, by_number, options.field_prefix + "columns"});

  const std::vector<double>& t = table.values.front();
  const auto at_line = [&](std::size_t row, const std::string& what) {
    throw InputError(source + ":" + std::to_string(row < table.line_of_row.size() ? table.line_of_row[row] : table.header_line) +
                     ": " + what);
  };
  constexpr std::size_t min_samples = 6;
  if (t.size() < min_samples)
    at_line(t.empty() ? 0 : t.size() - 1, std::to_string(t.size()) + " samples; a reference smooth to y''' needs at least " + std::to_string(min_samples));
  for (std::size_t k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1]))
      at_line(k, detail::column_text(columns.front(), table.fields.front()) + ": time does not increase (" +
                     format_number(t[k - 1]) + " s, then " + format_number(t[k]) + " s)");

  // The quantum and the noise are in the record's units: each column's own in SI.
  std::vector<ReferenceSmoothing> smoothing;
  for (std::size_t j = 1; j < columns.size(); ++j)
    smoothing.push_back({.quantum = options.quantum * columns[j].scale, .noise_rms = options.noise_rms * columns[j].scale});
  std::vector<double> time = std::move(table.values.front());
  table.values.erase(table.values.begin());
  return RecordedMotion{.curve = std::make_shared<const ReferenceSpline>(std::move(time), table.values, smoothing, source),
                        .task_space = task_space,
                        .source = source};
}

RecordedMotion load_reference_csv(const std::string& file, std::size_t count, bool task_space,
                                  const ReferenceRecordOptions& options) {
  return parse_reference_csv(read_text_file(file), file, count, task_space, options);
}

}  // namespace fsmc::io
