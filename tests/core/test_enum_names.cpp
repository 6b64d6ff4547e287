// The enum word tables (core/enum_names.hpp) on an enum of the test's own, whose words are known
// here: names, aliases, the order of values, the lists, and the parse error's words.
#include "fsmc/core/enum_names.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/enum_table_checks.hpp"
#include "support/input_error.hpp"

namespace fsmc {
namespace test_enums {
enum class Colour { red, green, blue };
}  // namespace test_enums

template <>
struct EnumNames<test_enums::Colour> {
  using C = test_enums::Colour;
  static constexpr std::array<EnumWord<C>, 5> words{
      {{C::red, "red"}, {C::green, "green"}, {C::blue, "blue"}, {C::red, "RED"}, {C::blue, "azure"}}};
  static constexpr std::string_view also = "(or RED, azure)";
};

namespace {

using test_enums::Colour;

TEST(EnumNames, AValuesFirstRowIsItsNameAndLaterRowsAreAliases) {
  test::check_enum_table<Colour>();
  EXPECT_EQ(to_string(Colour::red), "red");
  EXPECT_EQ(to_string(Colour::blue), "blue");
  EXPECT_EQ(parse_enum<Colour>("RED", "colour"), Colour::red);
  EXPECT_EQ(parse_enum<Colour>("azure", "colour"), Colour::blue);
  EXPECT_EQ(to_string(static_cast<Colour>(7)), "unknown");
}

TEST(EnumNames, ValuesAndWordsComeOnceInTheTablesOrder) {
  constexpr auto values = enum_values<Colour>();
  static_assert(values.size() == 3);
  EXPECT_EQ(values[0], Colour::red);
  EXPECT_EQ(values[1], Colour::green);
  EXPECT_EQ(values[2], Colour::blue);
  EXPECT_EQ(enum_word_list<Colour>(), "red | green | blue");
  EXPECT_EQ(enum_word_list<Colour>(", "), "red, green, blue");
}

TEST(EnumNames, AWordOutsideTheTableNamesTheFieldTheWordsAndWhatWasWritten) {
  const std::string message = test::input_error_of([] { (void)parse_enum<Colour>("Green", "--colour"); });
  EXPECT_EQ(message, "--colour: expected red, green or blue (or RED, azure), got 'Green'");
  try {
    (void)parse_enum<Colour>("x", "paint.colour");
  } catch (const InputError& e) {
    EXPECT_EQ(e.place().key, "paint.colour");
  }
  // A long text is cut (issue 20: a message stays readable).
  EXPECT_THAT(test::input_error_of([] { (void)parse_enum<Colour>(std::string(500, 'x'), "--colour"); }),
              ::testing::EndsWith("got '" + std::string(37, 'x') + "...'"));
}

}  // namespace
}  // namespace fsmc
