// libFuzzer: the record reader (record_csv.hpp) on arbitrary bytes. What it accepts must be a
// record whose every value is finite, in strictly increasing time; anything else is an InputError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/io/record_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const fsmc::SampledRecord record = fsmc::io::parse_record_csv(text, "fuzz.csv");
    for (std::size_t k = 0; k < record.size(); ++k) {
      if (!std::isfinite(record.t[k]) || !std::isfinite(record.u[k]) || !std::isfinite(record.y[k])) std::abort();
      if (k > 0 && !(record.t[k] > record.t[k - 1])) std::abort();
    }
  } catch (const fsmc::InputError&) {
    // The answer to a bad record.
  }
  return 0;
}
