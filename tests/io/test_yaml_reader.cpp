#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/input_error.hpp"
#include "fsmc/core/errors.hpp"
#include "fsmc/io/yaml_reader.hpp"

namespace fsmc::io {
namespace {

using test::input_error_of;

using ::testing::HasSubstr;
using ::testing::StartsWith;

const char* const kText =
    "name: demo\n"          // line 1
    "gains:\n"              // line 2
    "  k: 0.5\n"            // line 3
    "  phi: fast\n"         // line 4
    "  eps: .nan\n"         // line 5
    "  lim: .inf\n"         // line 6
    "  neg: -1\n"           // line 7
    "  point: [1, 2]\n"     // line 8
    "  n: 3\n";             // line 9

TEST(YamlSection, ReadsNumbersTextListsAndSections) {
  YamlSection root = YamlSection::parse(kText, "demo.yaml");
  EXPECT_EQ(root.text("name"), "demo");
  YamlSection gains = root.section("gains");
  EXPECT_EQ(gains.path(), "gains");
  EXPECT_DOUBLE_EQ(gains.number("k"), 0.5);
  EXPECT_TRUE(std::isinf(gains.number("lim", NumberRule::positive_or_infinite)));
  EXPECT_EQ(gains.numbers("point", 2), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(gains.integer("n"), 3);
  EXPECT_FALSE(gains.optional_number("absent").has_value());
}

TEST(YamlSection, ErrorsNameTheFileTheLineAndTheKeyPath) {
  YamlSection root = YamlSection::parse(kText, "demo.yaml");
  YamlSection gains = root.section("gains");
  EXPECT_EQ(input_error_of([&] { (void)gains.number("phi"); }),
            "demo.yaml:4: gains.phi: expected a finite number, got 'fast'");
  EXPECT_EQ(input_error_of([&] { (void)gains.number("eps"); }),
            "demo.yaml:5: gains.eps: expected a finite number, got .nan");
  EXPECT_EQ(input_error_of([&] { (void)gains.number("lim"); }),
            "demo.yaml:6: gains.lim: expected a finite number, got .inf");
  EXPECT_EQ(input_error_of([&] { (void)gains.number("neg", NumberRule::positive); }),
            "demo.yaml:7: gains.neg: expected a finite number > 0, got -1");
  EXPECT_THAT(input_error_of([&] { (void)gains.numbers("point", 3); }), HasSubstr("demo.yaml:8: gains.point: expected a list of 3"));
  EXPECT_THAT(input_error_of([&] { (void)gains.number("missing"); }), HasSubstr("gains.missing: missing key"));
  EXPECT_THAT(input_error_of([&] { (void)root.section("name"); }), HasSubstr("demo.yaml:1: name: expected a mapping"));
}

// Issue 21: the place is data too, for a caller (the Python module) that points into the file.
TEST(YamlSection, ErrorsCarryTheirPlaceAsData) {
  YamlSection root = YamlSection::parse(kText, "demo.yaml");
  YamlSection gains = root.section("gains");
  try {
    (void)gains.number("neg", NumberRule::positive);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.place().file, "demo.yaml");
    EXPECT_EQ(e.place().line, 7u);
    EXPECT_EQ(e.place().column, 8u);  // "  neg: -1": the value starts in column 8
    EXPECT_EQ(e.place().key, "gains.neg");
  }
  // A library's error, rethrown at the path its key names (not at the words of its message).
  try {
    gains.rethrow_at_path(InputError("a value the library refuses", "point"));
    ADD_FAILURE() << "returned";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "demo.yaml:8: a value the library refuses");
    EXPECT_EQ(e.place().line, 8u);
    EXPECT_EQ(e.place().key, "point");
  }
}

TEST(YamlSection, FinishRejectsKeysNobodyRead) {
  YamlSection root = YamlSection::parse("a: 1\nb: 2\nc: 3\n", "x.yaml");
  (void)root.number("a");
  root.allow("b");
  EXPECT_EQ(input_error_of([&] { root.finish(); }), "x.yaml:3: c: unknown key (expected one of: a, b)");
  (void)root.number("c");
  EXPECT_NO_THROW(root.finish());
}

TEST(YamlSection, AMissingKeyBesideANearMissIsCalledATypoWhenTheReaderNeverAsksForIt) {
  YamlSection root = YamlSection::parse("k: 1\nepsilom: 2\n", "t.yaml");
  (void)root.number("k");
  (void)root.number("epsilon");  // the near key stands in until the reader is done
  EXPECT_EQ(input_error_of([&] { root.finish(); }), "t.yaml:2: epsilon: missing key (is 'epsilom' a typo?)");
  YamlSection other = YamlSection::parse("k: 1\n", "t.yaml");
  EXPECT_EQ(input_error_of([&] { (void)other.number("disturbance_bound"); }), "t.yaml:1: disturbance_bound: missing key");
}

// Issue 11, finding 8: "is 'k_a' a typo?" when k_i was missing and k_a, read later, was right.
TEST(YamlSection, ANearKeyTheReaderAsksForLaterIsNoTypo) {
  YamlSection root = YamlSection::parse("k_pre: 1\nk_a: 2\nk_v: 3\n", "m.yaml");
  (void)root.number("k_pre");
  (void)root.number("k_i");
  EXPECT_EQ(input_error_of([&] { (void)root.number("k_a"); }), "m.yaml:1: k_i: missing key");
  YamlSection allowed = YamlSection::parse("c0: 1\n", "s.yaml");
  (void)allowed.number("c1");
  EXPECT_EQ(input_error_of([&] { allowed.allow("c0"); }), "s.yaml:1: c1: missing key");
}

// Issue 11, finding 6: yaml-cpp keeps both entries of a repeated key and answers with the first;
// a second document was ignored; invalid UTF-8 in `name:` failed at the end of a run.
TEST(YamlSection, ARepeatedKeyIsAnErrorAtItsSecondLine) {
  EXPECT_EQ(input_error_of([] { (void)YamlSection::parse("a: 1\nb: 2\na: 3\n", "d.yaml"); }),
            "d.yaml:3: a: the key appears twice (first at line 1)");
  YamlSection root = YamlSection::parse("s:\n  x: 1\n  x: 2\n", "d.yaml");
  EXPECT_EQ(input_error_of([&] { (void)root.section("s"); }), "d.yaml:3: s.x: the key appears twice (first at line 2)");
  EXPECT_THAT(input_error_of([] { (void)YamlSection::parse("? [a, b]\n: 1\n", "d.yaml"); }),
              HasSubstr("expected a plain key, got a list"));
}

TEST(YamlSection, ASecondDocumentIsAnError) {
  EXPECT_EQ(input_error_of([] { (void)YamlSection::parse("a: 1\n---\nb: 2\n", "two.yaml"); }),
            "two.yaml:2: a second YAML document ('---'); a file holds one");
  // yaml-cpp's LoadAll made endless documents of this (bad_alloc at 4 GB); found by the fuzzer.
  EXPECT_THAT(input_error_of([] { (void)YamlSection::parse(", #x\nname: a\n", "comma.yaml"); }), HasSubstr("comma.yaml:"));
  EXPECT_NO_THROW((void)YamlSection::parse("---\na: 1\n", "one.yaml"));
}

// Issue 20: a latin-1 byte in a comment was accepted, though non-UTF-8 text is refused.
TEST(YamlSection, TheWholeTextMustBeValidUtf8CommentsIncluded) {
  YamlSection root = YamlSection::parse("name: \"caf\xc3\xa9 \xe2\x82\xac\"  # \xc3\xa9t\xc3\xa9\n", "u.yaml");
  EXPECT_EQ(root.text("name"), "caf\xc3\xa9 \xe2\x82\xac");
  const auto refused = [](const std::string& text) { return input_error_of([&] { (void)YamlSection::parse(text, "u.yaml"); }); };
  EXPECT_EQ(refused("a: 1\nbad: \"x\xc3\x28\"\n"), "u.yaml:2: expected UTF-8 text, got the byte 0xC3 (save the file as UTF-8)");
  EXPECT_EQ(refused("a: 1  # caf\xe9\n"), "u.yaml:1: expected UTF-8 text, got the byte 0xE9 (save the file as UTF-8)");
  EXPECT_THAT(refused("long: \"\xc0\xaf\"\n"), HasSubstr("u.yaml:1: expected UTF-8 text"));           // overlong '/'
  EXPECT_THAT(refused("a: 1\nsurrogate: \"\xed\xa0\x80\"\n"), HasSubstr("u.yaml:2: expected UTF-8 text"));
  EXPECT_THAT(refused("a: 1\nhigh: \"\xf4\x90\x80\x80\"\n"), HasSubstr("u.yaml:2: expected UTF-8 text"));  // > U+10FFFF
}

// Issue 20: a `%` directive after `...` was accepted (yaml-cpp takes it as the start of a
// document no reader sees); other text there was refused with a message about a `---`.
TEST(YamlSection, NothingButCommentsMayFollowTheDocumentsEnd) {
  EXPECT_NO_THROW((void)YamlSection::parse("a: 1\n...\n# notes\n\n  \n", "end.yaml"));
  EXPECT_NO_THROW((void)YamlSection::parse("a: 1\n... # the end\n", "end.yaml"));
  EXPECT_EQ(input_error_of([] { (void)YamlSection::parse("a: 1\n...\n\n%YAML 1.2\n", "end.yaml"); }),
            "end.yaml:4: text after the document's end ('...' at line 2); a file holds one document");
  EXPECT_EQ(input_error_of([] { (void)YamlSection::parse("a: 1\n...\nb: 2\n", "end.yaml"); }),
            "end.yaml:3: text after the document's end ('...' at line 2); a file holds one document");
}

TEST(YamlSection, MalformedYamlNamesTheLine) {
  EXPECT_THAT(input_error_of([] { (void)YamlSection::parse("a: 1\nb: [1, 2\nc: 3\n", "bad.yaml"); }),
              HasSubstr("bad.yaml:"));
  EXPECT_THAT(input_error_of([] { (void)YamlSection::parse("a: 1\nb: [1, 2\nc: 3\n", "bad.yaml"); }),
              HasSubstr("malformed YAML"));
  EXPECT_EQ(input_error_of([] { (void)YamlSection::parse("- 1\n- 2\n", "list.yaml"); }),
            "list.yaml: expected a YAML mapping at the top level");
  EXPECT_THAT(input_error_of([] { (void)YamlSection::load_file("/nonexistent/file.yaml"); }),
              StartsWith("/nonexistent/file.yaml: cannot open the file"));
}

}  // namespace
}  // namespace fsmc::io
