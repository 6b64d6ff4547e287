// A measured record (t, u, y) as CSV, the input of `fuzzysmc identify --data`.
//
//   # servo 1, unit step at t = 0.02 s          <- '#' starts a comment, anywhere on a line
//   t_s,u_v,y_rad,current_a                     <- the header: the first line that is not blank
//   0,0,0,0.001
//   0.001,0,0,0.002
//
// The header names the columns; t (or t_s), u (or u_v) and y (or y_rad) are read, in any order,
// and any other column is ignored; a field may be written in double quotes ("t_s"), and a UTF-8
// byte order mark before the header is skipped. Units: t in s, u in V, y in rad. Every problem is one
// InputError line that names the file, the line and the column, e.g.
//   step.csv:17: column 'y' (field 3): expected a number, got 'abc'
// including what fsmc::find_issue finds in the record as a whole (too few samples, time not
// strictly increasing, irregular sampling, a constant input), placed at the row it concerns.
#pragma once

#include <string>

#include "fsmc/core/io_data.hpp"

namespace fsmc::io {

//! Reads and validates `file`.
[[nodiscard]] IoData load_io_data_csv(const std::string& file);
//! The same from text; `source_name` stands for the file in messages.
[[nodiscard]] IoData parse_io_data_csv(const std::string& text, const std::string& source_name);

//! The CSV text of a record: `comment` as '#' lines (one per line; empty: none), the header
//! `t_s,u_v,y_rad`, then one row per sample in the shortest text that reads back exactly.
[[nodiscard]] std::string io_data_to_csv(const IoData& data, const std::string& comment = "");

}  // namespace fsmc::io
