// A reference recorded elsewhere (a motion planner's output, a logged run, a CAM path), as CSV:
// t and one column per axis, or the end point's x and y for a mechanism that has one. Read as
// the record reader reads a measured record (record_csv.hpp: comments, delimiters, quotes, a
// header or field numbers), with that reader's --columns and --units forms:
//
//   columns: t=time,y1=x_position,y2=y_position    the header's names (or 1=t,2=y1,3=y2 by field)
//   units:   t=ms,y=mm                             y: every value column; y1, y2, ...: one
//
// The value columns are, for N axes, `y` (N = 1) or y1 .. yN; for the end point, x and y. Their
// units: rad, deg, rev or counts:N (N counts per revolution) for a rotary axis, m, mm or um for
// a linear one or for the end point (whose default is m, as every default here is SI).
// The record becomes a RecordedMotion whose spline (reference_spline.hpp) interpolates samples
// that are smooth and smooths, to the stated tolerance, a quantised or noisy record.
#pragma once

#include <cstddef>
#include <string>

#include "fsmc/core/motion.hpp"

namespace fsmc::io {

struct ReferenceRecordOptions {
  std::string columns;  //!< "t=NAME,y1=NAME" or "1=t,2=y1" (empty: the default names)
  std::string units;    //!< "t=ms,y=deg" (empty: s and SI)
  //! The record's quantum and noise in the record's own units (quantum: 1 with y=counts:4096 is
  //! one count); both 0: the samples are smooth, interpolate them.
  double quantum = 0.0;
  double noise_rms = 0.0;
  //! What messages put before the options' names: "motion." for a scenario's motion.columns,
  //! "--" for a command's --columns.
  std::string field_prefix = "motion.";
};

//! The record in `file` as `count` axes' references, or (task_space) the end point's x and y.
//! InputError naming the file and line, or the option, for anything it cannot read or fit.
[[nodiscard]] RecordedMotion load_reference_csv(const std::string& file, std::size_t count, bool task_space,
                                                const ReferenceRecordOptions& options = {});
//! The same from text; `source_name` stands for the file.
[[nodiscard]] RecordedMotion parse_reference_csv(const std::string& text, const std::string& source_name,
                                                 std::size_t count, bool task_space,
                                                 const ReferenceRecordOptions& options = {});

}  // namespace fsmc::io
