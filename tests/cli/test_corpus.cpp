// The bad-input corpus (tests/corpus/<reader>/...): every file is an input that must be refused
// with exit 2 (or the `# exit:` its second line gives), one line on stderr that names the file and
// matches the `# expect:` regular expression of its first line (the line, the key or the column),
// and nothing written; the line stays under 300 characters besides the file's path. One folder
// per reader, each fed to the command that reads it:
//   scenario/  simulate --scenario      gains/  simulate --controller fuzzy --gains
//   plant/     simulate --plant         motor/  identify --motor
//   csv/       identify --data          flc/    simulate --controller fuzzy --flc
// Crashes the fuzzers find (tests/fuzz) join it as files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace fsmc {
namespace {

namespace fs = std::filesystem;

struct CorpusFile {
  std::string reader;  //!< its folder
  fs::path file;
};

void PrintTo(const CorpusFile& c, std::ostream* os) { *os << c.reader << "/" << c.file.filename().string(); }

std::vector<CorpusFile> corpus() {
  std::vector<CorpusFile> files;
  for (const auto& folder : fs::directory_iterator(FSMC_SOURCE_DIR "/tests/corpus"))
    if (folder.is_directory())
      for (const auto& entry : fs::directory_iterator(folder.path()))
        files.push_back({folder.path().filename().string(), entry.path()});
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) { return a.file < b.file; });
  return files;
}

//! The value of `# key: value` in the file's first lines, or "".
std::string header_value(const std::string& text, const std::string& key) {
  const std::string tag = "# " + key + ": ";
  for (std::size_t start = 0, line = 0; line < 2 && start < text.size(); ++line) {
    const auto end = text.find('\n', start);
    const std::string row = text.substr(start, end - start);
    if (row.rfind(tag, 0) == 0) return row.substr(tag.size());
    start = end == std::string::npos ? text.size() : end + 1;
  }
  return "";
}

class BadInputCorpus : public ::testing::TestWithParam<CorpusFile> {};

TEST_P(BadInputCorpus, IsRefusedWithOneLineNamingTheFileAndNothingIsWritten) {
  const CorpusFile& c = GetParam();
  const std::string text = test::slurp(c.file);
  const std::string expect = header_value(text, "expect");
  ASSERT_FALSE(expect.empty()) << c.file << " has no '# expect:' first line";
  const std::string exit_text = header_value(text, "exit");
  const int exit_code = exit_text.empty() ? 2 : std::stoi(exit_text);

  const test::ScratchFolder scratch("corpus-" + c.reader + "-" + c.file.stem().string());
  const fs::path out = scratch / "out";
  const std::map<std::string, std::string> commands = {
      {"scenario", "simulate --quiet --scenario "}, {"gains", "simulate --quiet --controller fuzzy --gains "},
      {"plant", "simulate --quiet --plant "},       {"motor", "identify --out " + (out / "plant.yaml").string() + " --motor "},
      {"csv", "identify --out " + (out / "plant.yaml").string() + " --data "},
      {"flc", "simulate --quiet --controller fuzzy --flc "}};
  ASSERT_TRUE(commands.contains(c.reader)) << "no command reads the folder " << c.reader;
  const bool folder_output = c.reader == "scenario" || c.reader == "gains" || c.reader == "plant" || c.reader == "flc";
  const auto r = test::run_fuzzysmc(commands.at(c.reader) + c.file.string() + (folder_output ? " --out " + out.string() : ""));

  EXPECT_EQ(r.exit_code, exit_code) << r.err;
  EXPECT_EQ(test::line_count(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, ::testing::StartsWith("fuzzysmc: " + c.file.string())) << "the message does not name the file";
  EXPECT_THAT(r.err, ::testing::ContainsRegex(expect));
  // Under 300 characters besides the path the user gave (issue 20: echoed content is cut).
  EXPECT_LT(r.err.size() - std::min(r.err.size(), c.file.string().size()), 300u) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "output written for a refused input";
}

INSTANTIATE_TEST_SUITE_P(Files, BadInputCorpus, ::testing::ValuesIn(corpus()), [](const auto& test_info) {
  std::string name = test_info.param.reader + "_" + test_info.param.file.stem().string();
  std::replace_if(name.begin(), name.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }, '_');
  return name;
});

}  // namespace
}  // namespace fsmc
