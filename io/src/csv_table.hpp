// Internal to fsmc::io: a delimited text of named columns (a measured record, a recorded
// reference) read as it comes, every problem one InputError line naming the file, the line and
// the column. What the columns are is the caller's: the record reader asks for t, u and y
// (record_csv.cpp), the reference reader for t and one column per axis (reference_csv.cpp).
//
//   # servo 1, unit step at t = 0.02 s          <- '#' starts a comment anywhere on a line; a line
//   t_s,u_v,y_rad,current_a                        starting with '%' or '//' is one too
//   0,0,0,0.001                                 <- the header: the first line that is not blank
//
// The delimiter is the header's: a comma, else a semicolon (then a decimal comma, 0,25, is read
// as 0.25), else a tab, else runs of blanks. A field may be written in double quotes ("t_s"), a
// UTF-8 byte order mark before the header is skipped, and a header written as the comment line
// just above the first numbers ("# t u y") is read as one.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fsmc::io::detail {

//! One column the caller needs.
struct TableColumn {
  std::string role;                      //!< what messages call it: "t", "y", "y2"
  std::array<std::string, 2> names;      //!< header names accepted (the same twice for one)
  std::string mapped;                    //!< the user's name for it (--columns y=position), if any
  std::optional<std::size_t> number;     //!< 1-based field number (--columns 3=y): no header needed
  double scale = 1.0;                    //!< SI per unit
};

//! What a message about the columns suggests: "--columns t=NAME,u=NAME,y=NAME maps other names,
//! 1=t,2=u,3=y numbers them" has `by_name` "t=NAME,u=NAME,y=NAME" and `by_number` "1=t,2=u,3=y".
struct ColumnHints {
  std::string by_name, by_number;
  std::string option = "--columns";  //!< what the user sets them with (a scenario: motion.columns)
};

struct Table {
  std::vector<std::vector<double>> values;  //!< one per column asked for, in SI units, in its order
  std::vector<std::size_t> fields;          //!< each column's 0-based field
  std::vector<std::size_t> line_of_row;     //!< the text's line of every sample
  std::size_t header_line = 0;              //!< the header's line (a comment line, or the first line of data)
};

//! Reads every row; `source` names the text in messages.
[[nodiscard]] Table read_table(std::string_view text, const std::string& source, std::vector<TableColumn> columns,
                               const ColumnHints& hints);

//! "column 'y' (field 3, 'position')", as messages name a column.
[[nodiscard]] std::string column_text(const TableColumn& column, std::size_t field);

}  // namespace fsmc::io::detail
