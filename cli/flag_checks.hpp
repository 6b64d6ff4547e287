// The checks of numeric flags, as CLI11 validators: each refuses what is out of its range (NaN and
// infinity included, which CLI11's own Range lets through) with one line that names the flag and
// says the range in plain numbers, e.g.
//   fuzzysmc: --noise-percent: expected a number from 0 to 100, got 'nan' (see --help)
// Seeds are read digit by digit: CLI11 would turn "-1" and "99999999999999999999" into 2^64 - 1.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>

namespace fsmc::cli {

//! Whether the lowest value of a range is allowed itself.
enum class Lowest { included, excluded };

//! A finite number from `low` to `high` (above `low` with Lowest::excluded).
[[nodiscard]] CLI::Validator finite_in(double low, double high, Lowest lowest = Lowest::included);

//! A whole number from `low` to `high`, written in decimal digits.
[[nodiscard]] CLI::Validator whole_in(std::int64_t low, std::int64_t high);

//! A seed: a whole number from 0 to 2^64 - 1 in decimal digits, no sign, no wrap.
[[nodiscard]] CLI::Validator seed_value();

}  // namespace fsmc::cli
