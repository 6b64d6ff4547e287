// The record's CSV: exact round trips, the header's freedoms (order, aliases, extra columns,
// comments), and one message per problem that names the file, the line and the column.
#include "fsmc/io/io_data_csv.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "support/input_error.hpp"

namespace fsmc::io {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using test::input_error_of;

//! A valid record of n samples: u steps at sample 3, y a ramp.
std::string csv(std::size_t n = 60, const std::string& header = "t,u,y") {
  std::string text = header + "\n";
  for (std::size_t k = 0; k < n; ++k)
    text += std::to_string(0.001 * static_cast<double>(k)) + "," + (k < 3 ? "0" : "1") + "," +
            std::to_string(1e-4 * static_cast<double>(k)) + "\n";
  return text;
}

//! csv() with line `line` (1-based, the header is line 1) replaced.
std::string with_line(std::string text, std::size_t line, const std::string& replacement) {
  std::size_t start = 0;
  for (std::size_t i = 1; i < line; ++i) start = text.find('\n', start) + 1;
  const std::size_t end = text.find('\n', start);
  return text.replace(start, end - start, replacement);
}

TEST(IoDataCsv, RoundTripsEveryNumberExactly) {
  IoData data = make_io_data(1e-3, std::vector<double>(80, 0.0), std::vector<double>(80, 0.0), 0.5);
  for (std::size_t k = 0; k < data.size(); ++k) {
    data.u[k] = k < 10 ? 0.0 : std::sin(0.37 * static_cast<double>(k));
    data.y[k] = 1.0 / 3.0 * std::exp(-0.01 * static_cast<double>(k)) - 1e-17 * static_cast<double>(k);
  }
  const std::string text = io_data_to_csv(data, "made by a test\nsecond line");
  EXPECT_THAT(text, testing::StartsWith("# made by a test\n# second line\nt_s,u_v,y_rad\n"));
  const IoData back = parse_io_data_csv(text, "round.csv");
  EXPECT_EQ(back.t, data.t);
  EXPECT_EQ(back.u, data.u);
  EXPECT_EQ(back.y, data.y);
}

TEST(IoDataCsv, HeaderMayReorderAliasAndAddColumnsAndCommentsAreSkipped) {
  std::string text = "# a comment line\n\n  y_rad , current_a, t_s,u_v   # trailing comment\r\n";
  for (int k = 0; k < 50; ++k)
    text += std::to_string(2e-3 * k) + ",99," + std::to_string(0.01 * k) + "," + (k < 2 ? "0" : "1.5") + "\r\n";
  text += "\n# the end\n";
  const IoData d = parse_io_data_csv(text, "any.csv");
  ASSERT_EQ(d.size(), 50u);
  EXPECT_DOUBLE_EQ(d.t[3], 0.03);
  EXPECT_EQ(d.u[3], 1.5);
  EXPECT_DOUBLE_EQ(d.y[3], 6e-3);
}

struct BadCsv {
  const char* name;
  std::string text;
  const char* message;  //!< a regular expression after "bad.csv:"
};

void PrintTo(const BadCsv& bad, std::ostream* os) { *os << bad.name; }

class IoDataCsvBad : public ::testing::TestWithParam<BadCsv> {};

TEST_P(IoDataCsvBad, NamesTheFileTheLineAndTheColumn) {
  const std::string message = input_error_of([&] { (void)parse_io_data_csv(GetParam().text, "bad.csv"); });
  EXPECT_THAT(message, ContainsRegex(std::string("^bad\\.csv:") + GetParam().message)) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
}

INSTANTIATE_TEST_SUITE_P(
    Files, IoDataCsvBad,
    ::testing::Values(
        BadCsv{"not_a_number", with_line(csv(), 18, "0.016,1,abc"), R"(18: column 'y' \(field 3\): expected a number, got 'abc')"},
        BadCsv{"nan", with_line(csv(), 7, "0.005,nan,0"), R"(7: column 'u' \(field 2\): expected a finite number, got 'nan')"},
        BadCsv{"inf", with_line(csv(), 9, "0.007,1,-inf"), R"(9: column 'y' \(field 3\): expected a finite number, got '-inf')"},
        BadCsv{"time_not_increasing", with_line(csv(), 21, "0.018,1,0.0019"),
               R"(21: column 't' \(field 1\): time must increase strictly)"},
        BadCsv{"too_few_samples", csv(49), R"(50: only 49 samples, at least 50)"},
        BadCsv{"missing_column", csv(60, "t,u,position"), R"(1: header: missing column 'y' \(or 'y_rad'\); the header names: t, u, position)"},
        BadCsv{"duplicate_column", csv(60, "t,u,y,y_rad"), R"(1: header: column 'y' appears twice \(fields 3 and 4\))"},
        BadCsv{"short_row", with_line(csv(), 12, "0.010,1"), R"(12: expected 3 fields as in the header \(line 1\), got 2)"},
        BadCsv{"empty_field", with_line(csv(), 5, "0.003,,1"), R"(5: column 'u' \(field 2\): expected a number, got '')"},
        BadCsv{"trailing_garbage", with_line(csv(), 6, "0.004,1,2x"), R"(6: column 'y' \(field 3\): expected a number, got '2x')"},
        BadCsv{"no_header", "# only comments\n\n", R"(3: no header)"}),
    [](const auto& p) { return std::string(p.param.name); });

// Issue 11, finding 8: a UTF-8 byte order mark or a quoted header (as spreadsheets save CSV)
// was refused.
TEST(IoDataCsv, AByteOrderMarkAndQuotedFieldsAreRead) {
  const IoData plain = parse_io_data_csv(csv(), "plain.csv");
  for (const std::string& text : {"\xEF\xBB\xBF" + csv(), csv(60, "\"t\",\"u\",\"y\""), csv(60, "\"t\", \"u\" , \"y\""),
                                  with_line(csv(), 2, "\"0\",\"0\",\"0\"")}) {
    const IoData d = parse_io_data_csv(text, "quoted.csv");
    EXPECT_EQ(d.t, plain.t);
    EXPECT_EQ(d.u, plain.u);
    EXPECT_EQ(d.y, plain.y);
  }
  std::string with_note = "\"note, with a comma\",t,u,y\n";
  for (int k = 0; k < 60; ++k) with_note += "\"a, b\"," + std::to_string(1e-3 * k) + ",1,0\n";
  EXPECT_EQ(parse_io_data_csv(with_note, "note.csv").size(), 60u);
  EXPECT_THAT(input_error_of([] { (void)parse_io_data_csv(with_line(csv(), 4, "0.002,\"1\"x,0"), "q.csv"); }),
              HasSubstr("q.csv:4: column 'u' (field 2): expected a number, got '\"1\"x'"));
}

TEST(IoDataCsv, LoadsAFileAndNamesAMissingOne) {
  const auto path = std::filesystem::temp_directory_path() / ("fsmc-io-data-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path) << csv();
  EXPECT_EQ(load_io_data_csv(path.string()).size(), 60u);
  std::filesystem::remove(path);
  EXPECT_THAT(input_error_of([&] { (void)load_io_data_csv(path.string()); }), HasSubstr("cannot open"));
}

}  // namespace
}  // namespace fsmc::io
