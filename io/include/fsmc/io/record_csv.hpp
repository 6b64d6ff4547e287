// A measured record (t, u, y) as CSV, the input of `fuzzysmc identify --data`, read as it comes.
//
//   # servo 1, unit step at t = 0.02 s          <- '#' starts a comment anywhere on a line; a line
//   t_s,u_v,y_rad,current_a                        starting with '%' or '//' is one too
//   0,0,0,0.001                                 <- the header: the first line that is not blank
//   0.001,0,0,0.002
//
// The header names the columns; t (or t_s), u (or u_v) and y (or y_rad) are read, in any order,
// and any other column is ignored; RecordFormat maps other names (`--columns
// t=time,u=voltage,y=position`). The delimiter is the header's: a comma, else a semicolon (then a
// decimal comma, 0,25, is read as 0.25), else a tab, else runs of blanks. A field may be written
// in double quotes ("t_s"), and a UTF-8 byte order mark before the header is skipped.
// Units (`--units t=ms,y=deg`): t in s, ms or us; u in V or mV; y an angle in rad, deg, rev or
// counts:N (N counts per revolution), or a speed in rad/s, deg/s, rpm, rev/s or counts:N/s. The
// record comes back in SI (s, V, rad or rad/s), and the unit of y says which it is. Every problem
// is one InputError line that names the file, the line and the column, e.g.
//   step.csv:17: column 'y' (field 3): expected a number, got 'abc'
// including what fsmc::find_issue finds in the record as a whole (too few samples, time not
// strictly increasing, an input zero throughout), placed at the row it concerns.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "fsmc/core/sampled_record.hpp"

namespace fsmc::io {

//! How to read a record: the columns' names and the units.
struct RecordFormat {
  //! Header names of t, u and y; empty: the defaults (t or t_s, u or u_v, y or y_rad).
  std::string t_column, u_column, y_column;
  //! 1-based field numbers of t, u and y (--columns 1=t,3=y), which need no header; a record
  //! whose needed columns all have one may have no header at all.
  std::optional<std::size_t> t_field, u_field, y_field;
  //! A record without an input column (a step log that records only the encoder): u is this, V,
  //! on every sample.
  std::optional<double> input_constant_v;
  double seconds_per_t = 1.0;
  double volts_per_u = 1.0;
  double si_per_y = 1.0;  //!< rad (angle) or rad/s (speed) per unit of y
  std::string t_unit = "s", u_unit = "V", y_unit = "rad";
  //! What the unit of y says y is (angle for rad, deg, rev, counts:N; speed for rad/s, ...).
  OutputKind output = OutputKind::angle;
  bool y_unit_given = false;  //!< the unit of y was set (so `output` is the user's word)
};

//! "t=NAME,u=NAME,y=NAME" or by field number "1=t,3=y" (any of the three, in any order, the two
//! forms mixed) into `format`; InputError naming `field` for anything else.
void parse_record_columns(std::string_view text, RecordFormat& format, const std::string& field = "--columns");
//! "t=s|ms|us,u=V|mV|counts:N@V,y=UNIT" (any of the three) into `format`; InputError naming
//! `field`. `counts:255@12` reads a counted input (a PWM duty) whose 255 counts are 12 V.
void parse_record_units(std::string_view text, RecordFormat& format, const std::string& field = "--units");

//! Reads and validates `file`.
[[nodiscard]] SampledRecord load_record_csv(const std::string& file, const RecordFormat& format = {});
//! The same from text; `source_name` stands for the file in messages.
[[nodiscard]] SampledRecord parse_record_csv(const std::string& text, const std::string& source_name,
                                             const RecordFormat& format = {});

//! The CSV text of a record: `comment` as '#' lines (one per line; empty: none), the header
//! `t_s,u_v,y_rad`, then one row per sample in the shortest text that reads back exactly.
[[nodiscard]] std::string record_to_csv(const SampledRecord& data, const std::string& comment = "");

}  // namespace fsmc::io
