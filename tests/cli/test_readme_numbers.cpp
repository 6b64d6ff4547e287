// The README quotes numbers of the default study; each is followed by the JSON pointer of the
// value it quotes in results.json (`0.0019<!-- /verdict/0/fuzzy_ratio -->`). This test runs the
// default study (seed 1) and checks every quoted number against results.json at the precision
// the README prints it. Slow (the whole default study, about a minute); set FSMC_SKIP_SLOW to skip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "cli_runner.hpp"
#include "support/scratch_folder.hpp"

namespace fsmc {
namespace {

//! Significant digits written in a decimal literal ("0.0019" has 2, "2.40" has 3, "58" has 2).
int significant_digits(const std::string& literal) {
  std::string mantissa = literal.substr(0, literal.find_first_of("eE"));
  std::string digits;
  for (char c : mantissa)
    if (c >= '0' && c <= '9') digits += c;
  const auto first = digits.find_first_not_of('0');
  return first == std::string::npos ? 1 : static_cast<int>(digits.size() - first);
}

//! Every (number, JSON pointer) the README quotes as `number<!-- /pointer -->`. Scanned by hand:
//! GCC 12 warns inside <regex> under the sanitizers' -O2 build.
std::vector<std::pair<std::string, std::string>> quoted_numbers(const std::string& readme) {
  const auto is_number_char = [](char c) { return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+'; };
  std::vector<std::pair<std::string, std::string>> quoted;
  const std::string open = "<!-- /", close = " -->";
  for (auto at = readme.find(open); at != std::string::npos; at = readme.find(open, at + 1)) {
    const auto end = readme.find(close, at);
    if (end == std::string::npos) break;
    auto last = at;
    while (last > 0 && readme[last - 1] == ' ') --last;
    auto first = last;
    while (first > 0 && is_number_char(readme[first - 1])) --first;
    // A literal starts with a digit, a sign or a point; "e" alone belongs to a word.
    while (first < last && !(readme[first] >= '0' && readme[first] <= '9') && readme[first] != '.' && readme[first] != '-' && readme[first] != '+') ++first;
    if (first == last) continue;
    quoted.emplace_back(readme.substr(first, last - first), readme.substr(at + open.size() - 1, end - at - open.size() + 1));
  }
  return quoted;
}

TEST(ReadmeNumbers, SlowEveryQuotedNumberIsTheDefaultStudysValue) {
  if (std::getenv("FSMC_SKIP_SLOW")) GTEST_SKIP() << "FSMC_SKIP_SLOW is set";
  const std::string readme = test::slurp(std::string(FSMC_SOURCE_DIR) + "/README.md");
  const auto quoted = quoted_numbers(readme);
  ASSERT_GT(quoted.size(), 5u) << "the README quotes no numbers of the study";

  const test::ScratchFolder folder("readme-numbers");
  const auto r = test::run_fuzzysmc("benchmark --quiet --out " + (folder / "study").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto results = nlohmann::json::parse(test::slurp(folder / "study" / "results.json"));
  for (const auto& [literal, pointer] : quoted) {
    const nlohmann::json::json_pointer where(pointer);
    ASSERT_TRUE(results.contains(where)) << pointer;
    const double value = results.at(where).get<double>();
    const double quoted_value = std::stod(literal);
    // Equal when rounded to the digits the README shows.
    const int digits = significant_digits(literal);
    const double scale = std::pow(10.0, std::floor(std::log10(std::abs(value))) - digits + 1);
    EXPECT_NEAR(quoted_value, std::round(value / scale) * scale, 0.51 * scale) << pointer << " is " << value;
  }
}

}  // namespace
}  // namespace fsmc
