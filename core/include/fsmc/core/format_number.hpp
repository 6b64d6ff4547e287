// The one way we print a double wherever the text must read back exactly: CSV traces, YAML
// gains and plants, tuning histories, and the numbers error messages quote.
#pragma once

#include <string>

namespace fsmc {

//! Shortest decimal text that reads back to the same double ("0.1", "1e+06", "inf", "-inf",
//! "nan" included), as std::to_chars writes it.
[[nodiscard]] std::string format_number(double value);

}  // namespace fsmc
