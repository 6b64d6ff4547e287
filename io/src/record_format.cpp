// How a record's columns are named and what units they are in (record_csv.hpp's RecordFormat):
// the --columns and --units lists, read item by item. Reading the record is record_csv.cpp's.
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/parse_number.hpp"
#include "fsmc/core/word_list.hpp"
#include "fsmc/io/record_csv.hpp"
#include "csv_fields.hpp"
#include "unit_words.hpp"
#include "trimmed.hpp"

namespace fsmc::io {

// Named, not only unnamed: the unity build joins this file with record_csv.cpp, whose own
// helpers (trim among them) live in its unnamed namespace.
namespace record_format {
namespace {

//! Volts per count of "counts:N@V" (N counts are V volts, e.g. a PWM duty of 255 at 12 V); 0
//! when `unit` is not of that form.
double volts_per_count(std::string_view unit) {
  constexpr std::string_view prefix = "counts:";
  const auto at = unit.find('@');
  if (unit.substr(0, prefix.size()) != prefix || at == std::string_view::npos) return 0.0;
  const double counts = to_number(unit.substr(prefix.size(), at - prefix.size())).value_or(0.0);
  const double volts = to_number(unit.substr(at + 1)).value_or(0.0);
  return counts > 0.0 && volts > 0.0 && std::isfinite(counts) && std::isfinite(volts) ? volts / counts : 0.0;
}

}  // namespace
}  // namespace record_format

void parse_record_columns(std::string_view text, RecordFormat& format, const std::string& field) {
  using namespace record_format;
  for (const detail::ColumnItem& item : detail::column_items(text, field)) {
    auto set = [&](std::string& column, std::optional<std::size_t>& column_field) {
      if (item.number) column_field = item.number;
      else column = item.name;
    };
    switch (parse_enum<RecordColumn>(item.role, field + ": the column")) {
      case RecordColumn::t: set(format.t_column, format.t_field); break;
      case RecordColumn::u: set(format.u_column, format.u_field); break;
      case RecordColumn::y: set(format.y_column, format.y_field); break;
    }
  }
}

void parse_record_units(std::string_view text, RecordFormat& format, const std::string& field) {
  using namespace record_format;
  using detail::pi;
  for (const auto& [key, unit] : detail::key_values(text, field)) {
    if (key == "t") {
      const std::optional<double> seconds = detail::seconds_per(unit);
      if (!seconds) throw InputError(field + ": t: expected s, ms or us, got '" + std::string(unit) + "'");
      format.seconds_per_t = *seconds;
      format.t_unit = unit;
    } else if (key == "u") {
      if (unit == "V")
        format.volts_per_u = 1.0;
      else if (unit == "mV")
        format.volts_per_u = 1e-3;
      else if (const double per_count = volts_per_count(unit); per_count > 0.0)
        format.volts_per_u = per_count;
      else
        throw InputError(field + ": u: expected V, mV or counts:N@V (N counts are V volts), got '" + quoted_excerpt(unit) + "'");
      format.u_unit = unit;
    } else if (key == "y") {
      const std::array<std::pair<std::string_view, double>, 4> speeds = {
          std::pair{"rad/s", 1.0}, std::pair{"deg/s", pi / 180.0}, std::pair{"rpm", pi / 30.0},
          std::pair{"rev/s", 2.0 * pi}};
      double scale = detail::radians_per(unit).value_or(0.0);
      OutputKind kind = OutputKind::angle;
      for (const auto& [name, value] : speeds)
        if (unit == name) scale = value, kind = OutputKind::speed;
      if (const double n = detail::counts_per_revolution(unit, true); n > 0.0) scale = 2.0 * pi / n, kind = OutputKind::speed;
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

}  // namespace fsmc::io
