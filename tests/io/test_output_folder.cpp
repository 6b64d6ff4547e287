// The output policy (output_folder.hpp): what may be replaced, that a publish is whole, that a
// second run is locked out, and that what killed runs left is cleaned.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/file.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>

#include "fsmc/io/output_folder.hpp"
#include "fsmc/io/text_file.hpp"
#include "result_manifest.hpp"
#include "support/input_error.hpp"
#include "support/scratch_folder.hpp"

namespace fsmc::io {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using test::input_error_of;

//! Every file below `root` (hidden ones too) with its contents: the state a refusal must not change.
std::map<std::string, std::string> tree_of(const fs::path& root) {
  std::map<std::string, std::string> tree;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const std::string name = fs::relative(entry.path(), root).string();
    tree[name] = entry.is_regular_file() ? read_text_file(entry.path().string()) : std::string("<folder>");
  }
  return tree;
}

//! The PID of a process that has ended (a child that exited at once and was reaped).
long dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

void publish_set(const fs::path& target, const std::map<std::string, std::string>& files) {
  OutputFolder out(target, {});
  for (const auto& [name, content] : files) out.write(name, content);
  out.publish();
}

TEST(OutputFolder, PublishesANewFolderWithTheMarkerAndLeavesNothingBeside) {
  const test::ScratchFolder scratch("output-new");
  const fs::path target = scratch / "a" / "b" / "result";
  publish_set(target, {{"x.txt", "x\n"}, {"sub/y.csv", "1,2\n"}});
  EXPECT_EQ(tree_of(target), (std::map<std::string, std::string>{
                                 {std::string(output_marker), read_text_file((target / output_marker).string())},
                                 {"sub", "<folder>"},
                                 {"sub/y.csv", "1,2\n"},
                                 {"x.txt", "x\n"}}));
  EXPECT_EQ(tree_of(scratch / "a" / "b").size(), tree_of(target).size() + 1) << "staging or lock left beside";
}

TEST(OutputFolder, ReplacesAFolderItWroteWhole) {
  const test::ScratchFolder scratch("output-replace");
  const fs::path target = scratch / "result";
  publish_set(target, {{"old.txt", "old\n"}, {"kept-name.txt", "old\n"}});
  publish_set(target, {{"kept-name.txt", "new\n"}});
  EXPECT_FALSE(fs::exists(target / "old.txt")) << "the old set must go whole";
  EXPECT_EQ(read_text_file((target / "kept-name.txt").string()), "new\n");
  EXPECT_EQ(tree_of(scratch).size(), 3u) << "only result/, its marker and its file";
}

TEST(OutputFolder, AcceptsAnEmptyFolder) {
  const test::ScratchFolder scratch("output-empty");
  fs::create_directory(scratch / "empty");
  publish_set(scratch / "empty", {{"x.txt", "x\n"}});
  EXPECT_TRUE(fs::exists(scratch / "empty" / "x.txt"));
}

TEST(OutputFolder, WithoutAPublishNothingIsLeftNotEvenTheParentsItCreated) {
  const test::ScratchFolder scratch("output-abandon");
  {
    OutputFolder out(scratch / "new" / "deeper" / "result", {});
    out.write("x.txt", "x\n");
    EXPECT_TRUE(fs::exists(out.staging() / "x.txt"));
  }
  EXPECT_TRUE(tree_of(scratch).empty());
}

TEST(OutputFolder, AFailedRunLeavesTheOldSetAsItWas) {
  const test::ScratchFolder scratch("output-keep");
  const fs::path target = scratch / "result";
  publish_set(target, {{"old.txt", "old\n"}});
  const auto before = tree_of(scratch);
  {
    OutputFolder out(target, {});
    out.write("new.txt", "new\n");
  }  // the run failed before publish()
  EXPECT_EQ(tree_of(scratch), before);
}

struct Refusal {
  const char* name;
  const char* why;  //!< in the message
};

void PrintTo(const Refusal& r, std::ostream* os) { *os << r.name; }

class OutputFolderRefuses : public ::testing::TestWithParam<Refusal> {};

//! Builds the case's folder in `scratch` and returns the target (and the run's inputs).
std::pair<fs::path, std::vector<fs::path>> refusal_case(const std::string& name, const fs::path& scratch) {
  fs::create_directories(scratch / "d");
  std::ofstream(scratch / "d" / "notes.txt") << "precious\n";
  std::ofstream(scratch / "d" / "paper.yaml") << "name: x\n";
  std::ofstream(scratch / "afile") << "a file\n";
  fs::create_directory_symlink(scratch / "d", scratch / "link");
  if (name == "foreign_folder") return {scratch / "d", {}};
  if (name == "a_file") return {scratch / "afile", {}};
  if (name == "the_input_s_folder") return {scratch / "d", {scratch / "d" / "paper.yaml"}};
  if (name == "a_parent_of_the_input") return {scratch, {scratch / "d" / "paper.yaml"}};
  if (name == "a_symbolic_link") return {scratch / "link", {}};
  if (name == "the_current_folder") return {".", {}};
  if (name == "a_parent_of_the_current_folder") return {"..", {}};
  if (name == "the_root") return {"/", {}};
  if (name == "empty_text") return {"", {}};
  if (name == "a_parent_of_the_home_folder") return {scratch / "home" / "..", {}};
  if (name == "a_user_s_file_in_a_result") {
    fs::create_directories(scratch / "result" / "sub");
    std::ofstream(scratch / "result" / output_marker) << detail::manifest_header() << "x.txt\nsub/y.csv\n";
    std::ofstream(scratch / "result" / "x.txt") << "x\n";
    std::ofstream(scratch / "result" / "sub" / "y.csv") << "1\n";
    std::ofstream(scratch / "result" / "sub" / "mine.txt") << "precious\n";
    return {scratch / "result", {}};
  }
  if (name == "a_result_of_an_older_fuzzysmc") {
    fs::create_directories(scratch / "result");
    std::ofstream(scratch / "result" / output_marker) << "This folder was written by fuzzysmc.\n";
    std::ofstream(scratch / "result" / "x.txt") << "x\n";
    return {scratch / "result", {}};
  }
  return {scratch / "home", {}};
}

//! The home folder of a refusal case: the cases about it get one inside the scratch folder.
bool needs_home(const std::string& name) { return name.find("home") != std::string::npos; }

TEST_P(OutputFolderRefuses, WithAnInputErrorAndTouchesNothing) {
  const test::ScratchFolder scratch(std::string("output-refuse-") + GetParam().name);
  const auto [target, inputs] = refusal_case(GetParam().name, scratch);
  fs::create_directories(scratch / "home" / "me");
  const std::optional<std::string> home = std::getenv("HOME") ? std::optional<std::string>(std::getenv("HOME")) : std::nullopt;
  ::setenv("HOME", needs_home(GetParam().name) ? (scratch / "home").c_str() : "/nonexistent-home-of-the-test", 1);
  const auto before = tree_of(scratch);
  const std::string message = input_error_of([&] { OutputFolder out(target, inputs); });
  if (home) ::setenv("HOME", home->c_str(), 1);
  EXPECT_THAT(message, HasSubstr(GetParam().why));
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
  EXPECT_EQ(tree_of(scratch), before);
}

INSTANTIATE_TEST_SUITE_P(
    Policy, OutputFolderRefuses,
    ::testing::Values(Refusal{"foreign_folder", "was not written by fuzzysmc"}, Refusal{"a_file", "is a file"},
                      Refusal{"the_input_s_folder", "holds the input"}, Refusal{"a_parent_of_the_input", "holds the input"},
                      Refusal{"a_symbolic_link", "symbolic link"}, Refusal{"the_current_folder", "is the current folder"},
                      Refusal{"a_parent_of_the_current_folder", "contains the current folder"},
                      Refusal{"the_root", "root folder"}, Refusal{"empty_text", "expected a folder name"},
                      Refusal{"the_home_folder", "is the home folder"},
                      Refusal{"a_parent_of_the_home_folder", "holds the home folder"},
                      Refusal{"a_user_s_file_in_a_result", "holds sub/mine.txt, which fuzzysmc did not write"},
                      Refusal{"a_result_of_an_older_fuzzysmc", "does not list its files"}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(OutputFolder, ASecondRunIntoTheSameFolderIsRefusedWhileTheFirstHoldsTheLock) {
  const test::ScratchFolder scratch("output-lock");
  const fs::path target = scratch / "result";
  {
    OutputFolder first(target, {});
    EXPECT_THAT(input_error_of([&] { OutputFolder second(target, {}); }),
                HasSubstr("another fuzzysmc run (pid " + std::to_string(::getpid()) + ") is writing this folder"));
    first.write("x.txt", "first\n");
    first.publish();
  }
  publish_set(target, {{"x.txt", "third\n"}});  // the lock is free again
  EXPECT_EQ(read_text_file((target / "x.txt").string()), "third\n");
}

TEST(OutputFolder, ClearsWhatKilledRunsLeftInTheirStagingFoldersAndNothingElse) {
  const test::ScratchFolder scratch("output-stale");
  // Under the lock every staging folder of the target is stale: a dead PID, or one reused since.
  const fs::path dead = scratch / (".result.fuzzysmc-staging-" + std::to_string(dead_pid()));
  const fs::path reused = scratch / ".result.fuzzysmc-staging-1";
  const fs::path other = scratch / (".other.fuzzysmc-staging-" + std::to_string(dead_pid()));
  const fs::path holding = scratch / (".result.fuzzysmc-staging-" + std::to_string(dead_pid()));
  for (const fs::path& p : {dead, reused, other, holding}) {
    fs::create_directories(p / "sub");
    std::ofstream(p / output_marker) << detail::manifest_header() << "half.csv\nsub/part.csv\n";
    std::ofstream(p / "half.csv") << "1,";
    std::ofstream(p / "sub" / "part.csv") << "1,";
  }
  // A killed run's exchange had taken out a folder a user made at the target: their file stays.
  std::ofstream(holding / "sub" / "notes.txt") << "precious\n";
  publish_set(scratch / "result", {{"x.txt", "x\n"}});
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_FALSE(fs::exists(reused));
  EXPECT_TRUE(fs::exists(other)) << "another target's staging is not this run's business";
  EXPECT_FALSE(fs::exists(holding));
  const fs::path kept = scratch / ("result.fuzzysmc-kept-" + std::to_string(::getpid()));
  EXPECT_EQ(tree_of(kept), (std::map<std::string, std::string>{{"sub", "<folder>"}, {"sub/notes.txt", "precious\n"}}))
      << "only the listed files went; the user's file is kept at a visible name";
}

// Issue 20: a folder made at the target while a run wrote, or files a user put into an empty
// target meanwhile, were swapped out and deleted at publish (exit 0).
TEST(OutputFolder, AFolderThatAppearsAtTheTargetDuringTheRunIsGivenBackAndTheResultKeptBeside) {
  const test::ScratchFolder scratch("output-appears");
  const fs::path target = scratch / "result";
  OutputFolder out(target, {});
  out.write("x.txt", "new\n");
  fs::create_directories(target);  // after the check, before the publish
  std::ofstream(target / "notes.txt") << "precious\n";
  const auto before = tree_of(target);
  std::string message;
  try {
    out.publish();
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  const fs::path kept = scratch / ("result.fuzzysmc-unpublished-" + std::to_string(::getpid()));
  EXPECT_THAT(message, HasSubstr("notes.txt appeared there while this run wrote it"));
  EXPECT_THAT(message, HasSubstr("the new result is in '" + kept.string() + "'"));
  EXPECT_EQ(tree_of(target), before) << "the user's folder is as it was";
  EXPECT_EQ(read_text_file((kept / "x.txt").string()), "new\n");
  publish_set(scratch / "other", {{"y.txt", "y\n"}});
  EXPECT_THAT(input_error_of([&] { OutputFolder again(target, {}); }), HasSubstr("was not written by fuzzysmc"));
  EXPECT_TRUE(fs::exists(kept / "x.txt")) << "a later run's clean-up leaves the kept result alone";
}

TEST(OutputFolder, AFileAddedToTheOldResultDuringTheRunKeepsTheOldResultWhole) {
  const test::ScratchFolder scratch("output-filled");
  const fs::path target = scratch / "result";
  publish_set(target, {{"x.txt", "old\n"}});
  OutputFolder out(target, {});
  out.write("x.txt", "new\n");
  std::ofstream(target / "notes.txt") << "precious\n";
  const auto before = tree_of(target);
  EXPECT_THROW(out.publish(), std::runtime_error);
  EXPECT_EQ(tree_of(target), before);
  EXPECT_EQ(read_text_file((scratch / ("result.fuzzysmc-unpublished-" + std::to_string(::getpid())) / "x.txt").string()),
            "new\n");
}

TEST(OutputFolder, AFileThatAppearsAtTheTargetNameIsGivenBack) {
  const test::ScratchFolder scratch("output-file-appears");
  const fs::path target = scratch / "result";
  OutputFolder out(target, {});
  out.write("x.txt", "new\n");
  std::ofstream(target) << "precious\n";
  EXPECT_THROW(out.publish(), std::runtime_error);
  EXPECT_EQ(read_text_file(target.string()), "precious\n");
}

TEST(OutputFolder, AnEmptyFolderThatAppearsAtTheTargetIsReplaced) {
  const test::ScratchFolder scratch("output-empty-appears");
  const fs::path target = scratch / "result";
  {
    OutputFolder out(target, {});
    out.write("x.txt", "new\n");
    fs::create_directories(target);
    out.publish();
  }
  EXPECT_EQ(read_text_file((target / "x.txt").string()), "new\n");
  EXPECT_EQ(tree_of(scratch).size(), 3u) << "result/, its marker and x.txt: nothing kept beside";
}

TEST(OutputFolder, TheMarkerListsEveryFileWrittenOnce) {
  const test::ScratchFolder scratch("output-marker");
  const fs::path target = scratch / "result";
  {
    OutputFolder out(target, {});
    out.write("b.txt", "1\n");
    out.write("sub/./a.csv", "2\n");
    out.write("b.txt", "3\n");
    out.publish();
  }
  const std::optional<detail::Manifest> manifest = detail::read_manifest(target);
  ASSERT_TRUE(manifest.has_value());
  EXPECT_TRUE(manifest->lists_files);
  EXPECT_EQ(manifest->files, (std::vector<std::string>{"b.txt", "sub/a.csv"}));
  EXPECT_TRUE(detail::unlisted_entries(target).empty());
  OutputFolder out(scratch / "other", {});
  EXPECT_THROW(out.write("../escape.txt", "x"), std::logic_error);
  EXPECT_THROW(out.write(fs::path(output_marker), "x"), std::logic_error);
}

TEST(RemoveListed, RemovesTheListedFilesOnlyAndNeverThroughALink) {
  const test::ScratchFolder scratch("remove-listed");
  const fs::path folder = scratch / "result", elsewhere = scratch / "elsewhere";
  fs::create_directories(folder / "deep" / "er");
  fs::create_directories(elsewhere);
  std::ofstream(folder / output_marker) << detail::manifest_header() << "a.txt\ndeep/er/b.txt\nsub/c.txt\nlink.txt\n"
                                        << "../outside.txt\n/etc/passwd\n";
  std::ofstream(folder / "a.txt") << "a";
  std::ofstream(folder / "deep" / "er" / "b.txt") << "b";
  std::ofstream(elsewhere / "c.txt") << "not ours";
  std::ofstream(scratch / "outside.txt") << "not ours";
  fs::create_directory_symlink(elsewhere, folder / "sub");           // a link where a listed folder was
  fs::create_symlink(elsewhere / "c.txt", folder / "link.txt");     // a link at a listed file's name
  EXPECT_FALSE(detail::remove_listed(folder)) << "the links are not listed files: the folder stays";
  EXPECT_FALSE(fs::exists(folder / "a.txt"));
  EXPECT_FALSE(fs::exists(folder / "deep")) << "a listed file's folders go once empty";
  EXPECT_TRUE(fs::is_symlink(folder / "sub"));
  EXPECT_TRUE(fs::is_symlink(folder / "link.txt"));
  EXPECT_FALSE(fs::exists(folder / output_marker));
  EXPECT_EQ(read_text_file((elsewhere / "c.txt").string()), "not ours");
  EXPECT_EQ(read_text_file((scratch / "outside.txt").string()), "not ours");
  EXPECT_EQ(detail::unlisted_entries(folder), (std::vector<std::string>{"link.txt", "sub"}));
  fs::remove(folder / "sub");
  fs::remove(folder / "link.txt");
  EXPECT_TRUE(detail::remove_listed(folder));
  EXPECT_FALSE(fs::exists(folder));
}

TEST(RemoveStaleEntries, RemovesThoseOfEndedProcessesZombiesIncludedAndKeepsTheLiving) {
  const test::ScratchFolder scratch("stale-entries");
  const pid_t zombie = ::fork();
  if (zombie == 0) ::_exit(0);
  ::usleep(100'000);  // ended, not reaped yet: kill(pid, 0) still finds it
  for (const std::string& pid : {std::to_string(dead_pid()), std::to_string(zombie), std::string("1")})
    fs::create_directories(scratch / ("fsmc-plot-" + pid + "-abc"));
  remove_stale_entries(scratch, "fsmc-plot-");
  int status = 0;
  ::waitpid(zombie, &status, 0);
  EXPECT_EQ(tree_of(scratch), (std::map<std::string, std::string>{{"fsmc-plot-1-abc", "<folder>"}}));
}

TEST(OutputFolder, PutsBackTheOldSetThatAKilledTwoRenamePublishLeft) {
  const test::ScratchFolder scratch("output-restore");
  const fs::path old = scratch / (".result.fuzzysmc-old-" + std::to_string(dead_pid()));
  fs::create_directories(old);
  std::ofstream(old / output_marker) << "marker\n";
  std::ofstream(old / "old.txt") << "old\n";
  {
    OutputFolder out(scratch / "result", {});
    EXPECT_EQ(read_text_file((scratch / "result" / "old.txt").string()), "old\n");
  }
  EXPECT_FALSE(fs::exists(old));
}

TEST(ReplaceFiles, WritesEachFileWholeAndLeavesNoTemporary) {
  const test::ScratchFolder scratch("replace-files");
  std::ofstream(scratch / "plant.yaml") << "old\n";
  replace_files({{scratch / "plant.yaml", "new\n"}, {scratch / "new" / "fit.png", "png"}});
  EXPECT_EQ(read_text_file((scratch / "plant.yaml").string()), "new\n");
  EXPECT_EQ(read_text_file((scratch / "new" / "fit.png").string()), "png");
  EXPECT_EQ(tree_of(scratch).size(), 3u);
}

TEST(ReplaceFiles, AFailureBeforeTheRenamesLeavesTheOldFilesAndNoTemporary) {
  const test::ScratchFolder scratch("replace-files-fail");
  std::ofstream(scratch / "plant.yaml") << "old\n";
  fs::create_directories(scratch / "blocked");
  std::ofstream(scratch / "blocked" / "x") << "";
  const auto before = tree_of(scratch);
  // "blocked/x/fit.png": its folder is a file, so it cannot be written.
  EXPECT_THROW(replace_files({{scratch / "plant.yaml", "new\n"}, {scratch / "blocked" / "x" / "fit.png", "png"}}),
               std::runtime_error);
  EXPECT_EQ(tree_of(scratch), before);
}

TEST(ReplaceFiles, RemovesTheTemporariesOfRunsThatEnded) {
  const test::ScratchFolder scratch("replace-files-stale");
  const fs::path stale = scratch / (".plant.yaml.fuzzysmc-tmp-" + std::to_string(dead_pid()));
  std::ofstream(stale) << "half";
  replace_files({{scratch / "plant.yaml", "new\n"}});
  EXPECT_FALSE(fs::exists(stale));
}

TEST(CheckOutputFile, RefusesAFolderADeviceAnInputAndNoName) {
  const test::ScratchFolder scratch("check-output-file");
  std::ofstream(scratch / "data.csv") << "t,u,y\n";
  const fs::path inputs[] = {scratch / "data.csv"};
  EXPECT_THAT(input_error_of([&] { check_output_file(scratch.path(), inputs, "--out"); }), HasSubstr("is a folder"));
  EXPECT_THAT(input_error_of([&] { check_output_file("/dev/null", inputs, "--out"); }), HasSubstr("not a regular file"));
  EXPECT_THAT(input_error_of([&] { check_output_file(scratch / "." / "data.csv", inputs, "--plot"); }),
              HasSubstr("--plot '" + (scratch / "." / "data.csv").string() + "': is an input of this run"));
  EXPECT_THAT(input_error_of([&] { check_output_file("", inputs, "--out"); }), HasSubstr("expected a file name"));
  check_output_file(scratch / "plant.yaml", inputs, "--out");  // a new file is fine
}

}  // namespace
}  // namespace fsmc::io
