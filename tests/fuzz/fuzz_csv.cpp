// libFuzzer: the record reader (record_csv.hpp) on arbitrary bytes, in each of its ways of finding
// the columns (the first byte chooses). What it accepts must be a
// record whose every value is finite, in strictly increasing time; anything else is an InputError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/io/record_csv.hpp"

//! The first byte picks how the record is read: by header names, by field numbers (no header
//! needed), the two mixed, or without an input column.
fsmc::io::RecordFormat format_of(std::uint8_t choice) {
  fsmc::io::RecordFormat format;
  switch (choice % 4) {
    case 1: fsmc::io::parse_record_columns("1=t,2=u,3=y", format); break;
    case 2: fsmc::io::parse_record_columns("3=t,u=u,1=y", format); break;
    case 3: format.input_constant_v = 12.0; break;
    default: break;
  }
  return format;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    const fsmc::SampledRecord record = fsmc::io::parse_record_csv(text, "fuzz.csv", format_of(data[0]));
    for (std::size_t k = 0; k < record.size(); ++k) {
      if (!std::isfinite(record.t[k]) || !std::isfinite(record.u[k]) || !std::isfinite(record.y[k])) std::abort();
      if (k > 0 && !(record.t[k] > record.t[k - 1])) std::abort();
    }
  } catch (const fsmc::InputError&) {
    // The answer to a bad record.
  }
  return 0;
}
