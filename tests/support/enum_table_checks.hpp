// What every enum's word table (core/enum_names.hpp) must hold, checked once per enum by the
// tests of the library that owns it: each value has one name and parses back from it, aliases
// parse to their value, no word is used twice, and a word outside the table is refused with the
// field, every name and the text the user wrote.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <string_view>

#include "fsmc/core/enum_names.hpp"
#include "support/input_error.hpp"

namespace fsmc::test {

template <NamedEnum E>
void check_enum_table() {
  const auto& words = EnumNames<E>::words;
  std::set<std::string_view> seen;
  for (const EnumWord<E>& w : words) {
    EXPECT_TRUE(seen.insert(w.word).second) << "the word '" << w.word << "' is used twice";
    EXPECT_FALSE(w.word.empty());
    EXPECT_EQ(parse_enum<E>(w.word, "field"), w.value) << w.word;
  }
  std::set<E> values;
  for (const E value : enum_values<E>()) {
    EXPECT_TRUE(values.insert(value).second) << "enum_values lists a value twice";
    EXPECT_NE(to_string(value), "unknown");
    EXPECT_EQ(parse_enum<E>(to_string(value), "field"), value);
  }
  for (const EnumWord<E>& w : words) EXPECT_TRUE(values.contains(w.value)) << w.word;
  const std::string message = input_error_of([] { (void)parse_enum<E>("no such word", "--flag"); });
  EXPECT_THAT(message, ::testing::StartsWith("--flag: expected "));
  EXPECT_THAT(message, ::testing::EndsWith(", got 'no such word'"));
  for (const std::string_view name : enum_words<E>()) EXPECT_THAT(message, ::testing::HasSubstr(std::string(name)));
}

}  // namespace fsmc::test
