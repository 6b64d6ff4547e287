// The record's CSV: exact round trips, the header's freedoms (order, aliases, extra columns,
// comments), and one message per problem that names the file, the line and the column.
#include "fsmc/io/record_csv.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "support/input_error.hpp"

namespace fsmc::io {
namespace {

using test::input_error_of;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;

//! A valid record of n samples: u steps at sample 3, y a ramp.
std::string csv(std::size_t n = 60, const std::string& header = "t,u,y") {
  std::string text = header + "\n";
  for (std::size_t k = 0; k < n; ++k)
    text += std::to_string(0.001 * static_cast<double>(k)) + "," + (k < 3 ? "0" : "1") + "," +
            std::to_string(1e-4 * static_cast<double>(k)) + "\n";
  return text;
}

void expect_same_record(const SampledRecord& read, const SampledRecord& expected) {
  EXPECT_EQ(read.t, expected.t);
  EXPECT_EQ(read.u, expected.u);
  EXPECT_EQ(read.y, expected.y);
}

//! csv() with line `line` (1-based, the header is line 1) replaced.
std::string with_line(std::string text, std::size_t line, const std::string& replacement) {
  std::size_t start = 0;
  for (std::size_t i = 1; i < line; ++i) start = text.find('\n', start) + 1;
  const std::size_t end = text.find('\n', start);
  return text.replace(start, end - start, replacement);
}

TEST(RecordCsv, RoundTripsEveryNumberExactly) {
  SampledRecord data = make_sampled_record(1e-3, std::vector<double>(80, 0.0), std::vector<double>(80, 0.0), 0.5);
  for (std::size_t k = 0; k < data.size(); ++k) {
    data.u[k] = k < 10 ? 0.0 : std::sin(0.37 * static_cast<double>(k));
    data.y[k] = 1.0 / 3.0 * std::exp(-0.01 * static_cast<double>(k)) - 1e-17 * static_cast<double>(k);
  }
  const std::string text = record_to_csv(data, "made by a test\nsecond line");
  EXPECT_THAT(text, testing::StartsWith("# made by a test\n# second line\nt_s,u_v,y_rad\n"));
  const SampledRecord back = parse_record_csv(text, "round.csv");
  EXPECT_EQ(back.t, data.t);
  EXPECT_EQ(back.u, data.u);
  EXPECT_EQ(back.y, data.y);
}

TEST(RecordCsv, HeaderMayReorderAliasAndAddColumnsAndCommentsAreSkipped) {
  std::string text = "# a comment line\n\n  y_rad , current_a, t_s,u_v   # trailing comment\r\n";
  for (int k = 0; k < 50; ++k)
    text += std::to_string(2e-3 * k) + ",99," + std::to_string(0.01 * k) + "," + (k < 2 ? "0" : "1.5") + "\r\n";
  text += "\n# the end\n";
  const SampledRecord d = parse_record_csv(text, "any.csv");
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

class RecordCsvBad : public ::testing::TestWithParam<BadCsv> {};

TEST_P(RecordCsvBad, NamesTheFileTheLineAndTheColumn) {
  const std::string message = input_error_of([&] { (void)parse_record_csv(GetParam().text, "bad.csv"); });
  EXPECT_THAT(message, ContainsRegex(std::string("^bad\\.csv:") + GetParam().message)) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
}

INSTANTIATE_TEST_SUITE_P(
    Files, RecordCsvBad,
    ::testing::Values(BadCsv{"not_a_number", with_line(csv(), 18, "0.016,1,abc"),
                             R"(18: column 'y' \(field 3\): expected a number, got 'abc')"},
                      BadCsv{"nan", with_line(csv(), 7, "0.005,nan,0"),
                             R"(7: column 'u' \(field 2\): expected a finite number, got 'nan')"},
                      BadCsv{"inf", with_line(csv(), 9, "0.007,1,-inf"),
                             R"(9: column 'y' \(field 3\): expected a finite number, got '-inf')"},
                      BadCsv{"time_not_increasing", with_line(csv(), 21, "0.018,1,0.0019"),
                             R"(21: column 't' \(field 1\): time must increase strictly)"},
                      BadCsv{"too_few_samples", csv(49), R"(50: only 49 samples, at least 50)"},
                      BadCsv{"missing_column", csv(60, "t,u,position"),
                             R"(1: header: missing column 'y' \(or 'y_rad'\); the header names: t, u, position)"},
                      BadCsv{"duplicate_column", csv(60, "t,u,y,y_rad"),
                             R"(1: header: column 'y' appears twice \(fields 3 and 4\))"},
                      BadCsv{"short_row", with_line(csv(), 12, "0.010,1"),
                             R"(12: expected 3 fields as in the header \(line 1\), got 2)"},
                      BadCsv{"empty_field", with_line(csv(), 5, "0.003,,1"),
                             R"(5: column 'u' \(field 2\): expected a number, got '')"},
                      BadCsv{"trailing_garbage", with_line(csv(), 6, "0.004,1,2x"),
                             R"(6: column 'y' \(field 3\): expected a number, got '2x')"},
                      BadCsv{"no_header", "# only comments\n\n", R"(3: no header)"}),
    [](const auto& p) { return std::string(p.param.name); });

// Issue 11, finding 8: a UTF-8 byte order mark or a quoted header (as spreadsheets save CSV)
// was refused.
TEST(RecordCsv, AByteOrderMarkAndQuotedFieldsAreRead) {
  const SampledRecord plain = parse_record_csv(csv(), "plain.csv");
  for (const std::string& text : {"\xEF\xBB\xBF" + csv(), csv(60, "\"t\",\"u\",\"y\""), csv(60, "\"t\", \"u\" , \"y\""),
                                  with_line(csv(), 2, "\"0\",\"0\",\"0\"")}) {
    expect_same_record(parse_record_csv(text, "quoted.csv"), plain);
  }
  std::string with_note = "\"note, with a comma\",t,u,y\n";
  for (int k = 0; k < 60; ++k) with_note += "\"a, b\"," + std::to_string(1e-3 * k) + ",1,0\n";
  EXPECT_EQ(parse_record_csv(with_note, "note.csv").size(), 60u);
  EXPECT_THAT(input_error_of([] { (void)parse_record_csv(with_line(csv(), 4, "0.002,\"1\"x,0"), "q.csv"); }),
              HasSubstr("q.csv:4: column 'u' (field 2): expected a number, got '\"1\"x'"));
}

// Issue 10: records as people have them: other delimiters, comment styles, names and units.
TEST(RecordCsv, AnyCommonDelimiterAndCommentStyleReadsTheSameRecord) {
  const SampledRecord plain = parse_record_csv(csv(), "plain.csv");
  auto with_delimiter = [](std::string text, const std::string& d) {
    for (std::size_t at = 0; (at = text.find(',', at)) != std::string::npos; at += d.size()) text.replace(at, 1, d);
    return text;
  };
  std::string european = with_delimiter(csv(), ";");  // the decimal point becomes a comma too
  for (std::size_t at = 0; (at = european.find('.', at)) != std::string::npos;) european[at] = ',';
  for (const std::string& text :
       {with_delimiter(csv(), ";"), with_delimiter(csv(), "\t"), with_delimiter(csv(), "   "),
        with_delimiter(csv(), " \t "), european, "% MATLAB comment\n// C comment\n# shell comment\n" + csv()}) {
    expect_same_record(parse_record_csv(text, "any.csv"), plain);
  }
}

// Issue 20: a CR-only CSV read as one line of 43 KB, echoed whole in the message.
TEST(RecordCsv, EveryLineEndingReadsTheSameRecord) {
  const SampledRecord plain = parse_record_csv(csv(), "plain.csv");
  auto with_endings = [](std::string text, const std::string& ending) {
    for (std::size_t at = 0; (at = text.find('\n', at)) != std::string::npos; at += ending.size()) text.replace(at, 1, ending);
    return text;
  };
  for (const std::string ending : {"\r", "\r\n"}) expect_same_record(parse_record_csv(with_endings(csv(), ending), "e.csv"), plain);
  // Line numbers count CR-only lines as lines.
  EXPECT_THAT(input_error_of([&] { (void)parse_record_csv(with_endings(with_line(csv(), 5, "0.003,1,x"), "\r"), "cr.csv"); }),
              HasSubstr("cr.csv:5: column 'y'"));
}

TEST(RecordCsv, AMessageQuotesAtMostAShortPieceOfALongCellOrHeader) {
  const std::string cell(100'000, '9');
  const std::string long_cell = input_error_of([&] { (void)parse_record_csv(with_line(csv(), 4, "0.002,1," + cell + "x"), "l.csv"); });
  EXPECT_THAT(long_cell, HasSubstr("l.csv:4: column 'y' (field 3): expected a number, got '" + cell.substr(0, 37) + "...'"));
  EXPECT_LT(long_cell.size(), 300u);
  std::string header = "t,u";
  for (int i = 0; i < 5000; ++i) header += ",c" + std::to_string(i);
  const std::string wide = input_error_of([&] { (void)parse_record_csv(csv(60, header), "w.csv"); });
  EXPECT_THAT(wide, HasSubstr("w.csv:1: header: missing column 'y'"));
  EXPECT_THAT(wide, HasSubstr("the header names: t, u, c0, c1, c2, c3, c4, c5 and 4994 more"));
  EXPECT_LT(wide.size(), 300u);
}

// Issue 20, records as they come: none of three public lab record sets read on the first try.
TEST(RecordCsv, ARecordWithoutAHeaderReadsByFieldNumbersAndAHeaderMayStandInAComment) {
  const SampledRecord plain = parse_record_csv(csv(), "plain.csv");
  const std::string numbers = csv().substr(csv().find('\n') + 1);  // no header line
  RecordFormat by_number;
  parse_record_columns("1=t,2=u,3=y", by_number);
  EXPECT_EQ(by_number.t_field, 1u);
  EXPECT_EQ(by_number.y_field, 3u);
  expect_same_record(parse_record_csv(numbers, "n.csv", by_number), plain);
  expect_same_record(parse_record_csv(csv(), "h.csv", by_number), plain);  // a header line is then skipped
  RecordFormat mixed;  // numbers and names together
  parse_record_columns("1=t,u=u,3=y", mixed);
  expect_same_record(parse_record_csv(csv(), "m.csv", mixed), plain);
  // The header as a comment line above the numbers (as loggers and Octave's save write it).
  expect_same_record(parse_record_csv("# made by a logger\n# t u y\n" + numbers, "c.csv"), plain);
  expect_same_record(parse_record_csv("% t, u, y\n" + numbers, "c.csv"), plain);
  EXPECT_THAT(input_error_of([&] { (void)parse_record_csv("# no names here\n" + numbers, "x.csv"); }),
              HasSubstr("x.csv:2: no header: this first line holds numbers only"));
  EXPECT_THAT(input_error_of([&] { (void)parse_record_csv(numbers, "x.csv", [] {
                RecordFormat f;
                parse_record_columns("1=t,2=u,5=y", f);
                return f;
              }()); }),
              HasSubstr("x.csv:1: --columns 5=y: the line has 3 fields"));
  EXPECT_THAT(input_error_of([] { RecordFormat f; parse_record_columns("0=t", f); }), HasSubstr("expected 1 to 10000"));
}

TEST(RecordCsv, ASignedNumberWithAPlusReads) {
  const SampledRecord plain = parse_record_csv(csv(), "plain.csv");
  std::string plus = "t,u,y\n";
  for (std::size_t k = 0; k < plain.size(); ++k)
    plus += "+" + std::to_string(plain.t[k]) + ",+" + std::to_string(plain.u[k]) + "," + std::to_string(plain.y[k]) + "\n";
  const SampledRecord read = parse_record_csv(plus, "plus.csv");
  EXPECT_EQ(read.u, plain.u);
  EXPECT_THAT(input_error_of([&] { (void)parse_record_csv(with_line(csv(), 4, "0.002,+-1,0"), "p.csv"); }),
              HasSubstr("p.csv:4: column 'u' (field 2): expected a number, got '+-1'"));
}

TEST(RecordCsv, ARecordWithoutAnInputColumnTakesAConstantInput) {
  std::string encoder_only = "t,y\n";
  for (std::size_t k = 0; k < 60; ++k)
    encoder_only += std::to_string(0.001 * static_cast<double>(k)) + "," + std::to_string(1e-4 * static_cast<double>(k * k)) + "\n";
  RecordFormat format;
  format.input_constant_v = 12.0;
  const SampledRecord read = parse_record_csv(encoder_only, "step.csv", format);
  EXPECT_EQ(read.u, std::vector<double>(60, 12.0));
  format.input_constant_v = 0.0;
  EXPECT_THAT(input_error_of([&] { (void)parse_record_csv(encoder_only, "zero.csv", format); }),
              HasSubstr("zero.csv:2: --input-constant: the input is zero on every sample"));
}

TEST(RecordCsv, ACountedInputIsReadInVolts) {
  RecordFormat format;
  parse_record_units("u=counts:255@12", format);
  EXPECT_DOUBLE_EQ(format.volts_per_u, 12.0 / 255.0);
  const SampledRecord read = parse_record_csv(with_line(csv(), 5, "0.003,255,0.0003"), "pwm.csv", format);
  EXPECT_DOUBLE_EQ(read.u[3], 12.0);
  EXPECT_DOUBLE_EQ(read.u[4], 12.0 / 255.0);  // a count of 1
  for (const char* bad : {"u=counts:255", "u=counts:0@12", "u=counts:255@-1", "u=counts:x@12"})
    EXPECT_THAT(input_error_of([&] { RecordFormat f; parse_record_units(bad, f); }), HasSubstr("counts:N@V"));
}

TEST(RecordCsv, ColumnsAreMappedAndUnitsConvertedToSi) {
  // time in microseconds at irregular instants, voltage, position in encoder counts of 4096 per turn.
  std::string text = "time,voltage,position,temperature\n";
  for (int k = 0; k < 60; ++k)
    text +=
        std::to_string(1000 * k + (k % 3) * 137) + "," + (k < 3 ? "0" : "12") + "," + std::to_string(2 * k) + ",25\n";
  RecordFormat format;
  parse_record_columns("t=time, u=voltage, y=position", format);
  parse_record_units("t=us,y=counts:4096", format);
  EXPECT_EQ(format.output, OutputKind::angle);
  const SampledRecord d = parse_record_csv(text, "encoder.csv", format);
  ASSERT_EQ(d.size(), 60u);
  EXPECT_DOUBLE_EQ(d.t[4], 4137e-6);
  EXPECT_EQ(d.u[4], 12.0);
  EXPECT_DOUBLE_EQ(d.y[4], 8.0 * 2.0 * 3.14159265358979323846 / 4096.0);
  EXPECT_FALSE(d.uniformly_sampled());  // accepted as it is: the fit discretises every interval
  // A speed in rpm, and in degrees per second.
  RecordFormat rpm;
  parse_record_units("y=rpm", rpm);
  EXPECT_EQ(rpm.output, OutputKind::speed);
  EXPECT_TRUE(rpm.y_unit_given);
  EXPECT_DOUBLE_EQ(parse_record_csv(csv(), "rpm.csv", rpm).y[30], 30e-4 * 3.14159265358979323846 / 30.0);
  RecordFormat degrees;
  parse_record_units("y=deg/s, t=ms, u=mV", degrees);
  EXPECT_EQ(degrees.output, OutputKind::speed);
  const SampledRecord g = parse_record_csv(csv(), "deg.csv", degrees);
  EXPECT_DOUBLE_EQ(g.t[10], 0.01 * 1e-3);
  EXPECT_DOUBLE_EQ(g.u[10], 1e-3);
  EXPECT_DOUBLE_EQ(g.y[10], 1e-3 * 3.14159265358979323846 / 180.0);
}

TEST(RecordCsv, MappedColumnsAndUnitsSayWhatIsWrongInOneLine) {
  RecordFormat format;
  parse_record_columns("t=time,u=voltage,y=position", format);
  std::string text = "time,voltage,angle\n";
  EXPECT_THAT(input_error_of([&] { (void)parse_record_csv(text, "m.csv", format); }),
              HasSubstr("m.csv:1: header: missing column 'position'; the header names: time, voltage, angle"));
  std::string good = csv(60, "time,voltage,position");
  EXPECT_THAT(input_error_of([&] { (void)parse_record_csv(with_line(good, 9, "0.007,1,x"), "m.csv", format); }),
              HasSubstr("m.csv:9: column 'y' (field 3, 'position'): expected a number, got 'x'"));
  RecordFormat f;
  EXPECT_THAT(input_error_of([&] { parse_record_units("y=furlongs", f); }), HasSubstr("--units: y: expected an angle"));
  EXPECT_THAT(input_error_of([&] { parse_record_units("t=min", f); }), HasSubstr("--units: t: expected s, ms or us"));
  EXPECT_THAT(input_error_of([&] { parse_record_units("y=counts:0", f); }), HasSubstr("--units: y"));
  EXPECT_THAT(input_error_of([&] { parse_record_columns("x=time", f); }), HasSubstr("--columns: the column: expected t, u or y, got 'x'"));
  EXPECT_THAT(input_error_of([&] { parse_record_columns("t", f); }), HasSubstr("--columns: expected key=value"));
}

TEST(RecordCsv, LoadsAFileAndNamesAMissingOne) {
  const auto path = std::filesystem::temp_directory_path() / ("fsmc-io-data-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path) << csv();
  EXPECT_EQ(load_record_csv(path.string()).size(), 60u);
  std::filesystem::remove(path);
  EXPECT_THAT(input_error_of([&] { (void)load_record_csv(path.string()); }), HasSubstr("cannot open"));
}

}  // namespace
}  // namespace fsmc::io
