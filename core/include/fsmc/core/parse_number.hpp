// Text to number, one way for every reader that is not YAML (YAML numbers follow YAML's own
// grammar, ".inf" included, and yaml-cpp reads them): CSV cells, .fll and .fis files, flag
// values, the tuner's NAME=NUMBER lists. The whole text must be the number: C syntax as
// std::from_chars reads it ("0.5", "1e-3", "inf", "nan"), a leading '+' allowed ("+0.5", as
// spreadsheets export signed columns); no blanks, no trailing text, no hexadecimal.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace fsmc {

//! The number the whole text is, or nullopt (empty, blanks, trailing text, out of range).
[[nodiscard]] std::optional<double> to_number(std::string_view text) noexcept;

//! The whole text in decimal digits as an unsigned number, or nullopt (a sign, blanks, overflow).
[[nodiscard]] std::optional<std::uint64_t> to_whole_number(std::string_view text) noexcept;

//! to_number, finite; otherwise InputError "<field>: expected a finite number, got '<text>'"
//! (the text cut as quoted_excerpt cuts it), with place().key = field.
[[nodiscard]] double parse_number(std::string_view text, const std::string& field);

}  // namespace fsmc
