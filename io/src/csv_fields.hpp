// Internal to fsmc::io: a delimited line cut into its fields, as the record reader
// (record_csv.cpp) reads a CSV line and the format reader (record_format.cpp) a --columns list.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/parse_number.hpp"
#include "fsmc/core/word_list.hpp"

#include "trimmed.hpp"

namespace fsmc::io::detail {

//! The fields of a line, each trimmed; a field in double quotes (as spreadsheets write headers,
//! RFC 4180) is its inside, which may hold the delimiter (a doubled quote inside stays two:
//! neither our column names nor numbers hold one). Text after a closing quote keeps the field as
//! written, so that the message shows it. With blanks as the delimiter, a run of them is one.
inline std::vector<std::string_view> split_fields(std::string_view line, char delimiter) {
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
    std::string_view field = trimmed(line.substr(from, end - from));
    if (!field.empty() && field.front() == '"') {
      const std::size_t open = static_cast<std::size_t>(field.data() - line.data());
      std::size_t close = open + 1;
      while ((close = line.find('"', close)) != npos && close + 1 < line.size() && line[close + 1] == '"') close += 2;
      if (close != npos) {
        end = line.find(delimiter, close);
        const bool clean = trimmed(line.substr(close + 1, end - close - 1)).empty();
        field = clean ? line.substr(open + 1, close - open - 1) : trimmed(line.substr(from, end - from));
      }
    }
    fields.push_back(field);
    if (end == npos) return fields;
    from = end + 1;
  }
}

//! "key=value" items of a comma-separated list (--columns, --units), each trimmed; InputError
//! naming `field` for an item of another form.
inline std::vector<std::pair<std::string_view, std::string_view>> key_values(std::string_view text, const std::string& field) {
  std::vector<std::pair<std::string_view, std::string_view>> items;
  for (const std::string_view item : split_fields(text, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string_view::npos || trimmed(item.substr(0, eq)).empty() || trimmed(item.substr(eq + 1)).empty())
      throw InputError(field + ": expected key=value items separated by commas, got '" + std::string(item) + "'");
    items.emplace_back(trimmed(item.substr(0, eq)), trimmed(item.substr(eq + 1)));
  }
  return items;
}

//! One item of a --columns list: the role a column plays and either the header name it has
//! ("y=position") or its 1-based field number ("3=y").
struct ColumnItem {
  std::string_view role;
  std::string_view name;              //!< empty when given by number
  std::optional<std::size_t> number;  //!< the field number, 1 to 10000
};

//! The items of a --columns list, "role=NAME" and "N=role" mixed; InputError naming `field`.
inline std::vector<ColumnItem> column_items(std::string_view text, const std::string& field) {
  std::vector<ColumnItem> items;
  for (const auto& [key, value] : key_values(text, field)) {
    if (key.find_first_not_of("0123456789") != std::string_view::npos) {
      items.push_back({key, value, std::nullopt});
      continue;
    }
    const std::uint64_t n = to_whole_number(key).value_or(0);
    if (n == 0 || n > 10'000) throw InputError(field + ": field number '" + quoted_excerpt(key) + "': expected 1 to 10000", field);
    items.push_back({value, {}, static_cast<std::size_t>(n)});
  }
  return items;
}

}  // namespace fsmc::io::detail
