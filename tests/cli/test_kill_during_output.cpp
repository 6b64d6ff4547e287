// Issue 11, finding 2: a run killed with SIGKILL must leave its output folder either the old
// complete set or the new complete set, never a mix or nothing; and the next run removes what the
// killed one left (its staging folder, the plot's scratch folder in $TMPDIR).
//
// Each command is killed at seeded random moments, and at the publish itself through strace's
// syscall tampering: on entering the exchange (renameat2), and right after it (the exit of
// renameat2 is held back and the process killed while the old set still waits to be removed).
// strace is optional: without it (or without ptrace) only the random kills run, and the test says so.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.hpp"

namespace fsmc {
namespace {

namespace fs = std::filesystem;
using Set = std::map<std::string, std::string>;

bool is_number_char(char c) { return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == '-' || c == '+'; }

//! Replaces every number written right after `prefix` (and, when `suffix` is not empty, followed
//! by it) with T. No std::regex: GCC 12 warns inside <regex> under the sanitizers' -O2 build.
void mask_numbers(std::string& text, const std::string& prefix, const std::string& suffix) {
  for (auto at = text.find(prefix); at != std::string::npos; at = text.find(prefix, at + 1)) {
    const auto first = at + prefix.size();
    auto last = first;
    while (last < text.size() && is_number_char(text[last])) ++last;
    if (last == first || text.compare(last, suffix.size(), suffix) != 0) continue;
    text.replace(first, last - first, "T");
  }
}

//! The folder's files and contents, with the wall times each run prints set aside (two runs of
//! the same command write the same bytes otherwise).
Set set_of(const fs::path& folder) {
  Set set;
  if (!fs::exists(folder)) return set;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file()) {
      std::string content = test::slurp(entry.path());
      mask_numbers(content, "\"time_s\": ", "");
      mask_numbers(content, "took ", " s");
      mask_numbers(content, ", ", " s;");
      set[fs::relative(entry.path(), folder).string()] = content;
    }
  return set;
}

std::string listing(const Set& set) {
  std::string names;
  for (const auto& [name, content] : set) names += name + " (" + std::to_string(content.size()) + " bytes) ";
  return names.empty() ? "(nothing)" : names;
}

//! Starts `program arguments...` from the source folder with TMPDIR set, its output discarded.
pid_t start(const std::vector<std::string>& command, const fs::path& tmpdir) {
  const pid_t child = ::fork();
  if (child == 0) {
    if (::chdir(FSMC_SOURCE_DIR) != 0) ::_exit(126);
    ::setenv("TMPDIR", tmpdir.c_str(), 1);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
    std::vector<char*> argv;
    for (const std::string& word : command) argv.push_back(const_cast<char*>(word.c_str()));
    argv.push_back(nullptr);
    ::execvp(argv[0], argv.data());
    ::_exit(127);
  }
  return child;
}

int wait_for(pid_t child) {
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

bool strace_works() {
  static const bool works = [] {
    const pid_t child = start({"strace", "-qq", "-o", "/dev/null", "true"}, fs::temp_directory_path());
    const int status = wait_for(child);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }();
  return works;
}

ino_t inode_of(const fs::path& p) {
  struct stat s {};
  return ::stat(p.c_str(), &s) == 0 ? s.st_ino : 0;
}

struct KillPlan {
  const char* name;
  std::vector<std::string> arguments;  //!< the command killed, without --out
  int random_kills;
  double longest_s;  //!< the random moments are drawn in [0, longest_s)
  unsigned seed;
  bool kill_entering_exchange = true;  //!< (the same code for every command: once is enough for the slow one)
};

void PrintTo(const KillPlan& p, std::ostream* os) { *os << p.name; }

class KillDuringOutput : public ::testing::TestWithParam<KillPlan> {};

TEST_P(KillDuringOutput, LeavesTheOldOrTheNewCompleteSetAndTheNextRunCleansUp) {
  const KillPlan& plan = GetParam();
  const test::ScratchFolder scratch(std::string("kill-") + plan.name);
  const fs::path tmpdir = scratch / "tmp", parent = scratch / "out", target = parent / "t";
  fs::create_directories(tmpdir);
  // The paper's case on its reduced truth over a 2 s motion: the same outputs, in a fraction of
  // the time (the kills, not the physics, are under test).
  std::string paper = test::paper_yaml();
  for (const auto& [from, to] : {std::pair{"  kind: mechanism", "  kind: reduced"}, {"  duration_s: 10 ", "  duration_s: 2 "},
                                 {"  duration_s: 10\n", "  duration_s: 2\n"}})
    if (const auto at = paper.find(from); at != std::string::npos) paper.replace(at, std::string(from).size(), to);
  const fs::path scenario = scratch / "fast.yaml";
  std::ofstream(scenario) << paper;
  auto command = [&](std::vector<std::string> prefix) {
    prefix.push_back(FSMC_EXECUTABLE);
    prefix.insert(prefix.end(), plan.arguments.begin(), plan.arguments.end());
    prefix.insert(prefix.end(), {"--scenario", scenario.string(), "--out", target.string()});
    return prefix;
  };

  // The old set: another command's result, so that a mix of old and new files shows in the list.
  ASSERT_EQ(test::run_fuzzysmc("simulate --quiet --controller classic --scenario " + scenario.string() + " --out " +
                               target.string())
                .exit_code,
            0);
  const Set old_set = set_of(target);
  ASSERT_GE(old_set.size(), 3u);

  std::vector<std::pair<std::string, Set>> after_kills;  // what each kill left, judged at the end
  std::mt19937 random(plan.seed);
  std::uniform_real_distribution<double> moment(0.0, plan.longest_s);
  for (int k = 0; k < plan.random_kills; ++k) {
    const double at_s = moment(random);
    const pid_t child = start(command({}), tmpdir);
    std::this_thread::sleep_for(std::chrono::duration<double>(at_s));
    ::kill(child, SIGKILL);
    wait_for(child);
    after_kills.emplace_back("random kill at " + std::to_string(at_s) + " s", set_of(target));
  }

  bool exchange_killed = false;
  Set staged_old;  // what the staging folder held after the exchange: the set it replaced
  if (strace_works()) {
    // On entering the exchange: the new set is complete beside the old, which stays.
    const Set before = set_of(target);
    if (plan.kill_entering_exchange) {
      const pid_t tracer = start(command({"strace", "-qq", "-o", "/dev/null", "-e", "trace=renameat2", "-e",
                                          "inject=renameat2:signal=KILL:when=1"}),
                                 tmpdir);
      wait_for(tracer);
      EXPECT_EQ(set_of(target), before) << "killed as the exchange began";
      after_kills.emplace_back("killed entering the exchange", set_of(target));
    }

    // Right after the exchange, before the old set is removed: the process is held in the
    // syscall's exit and killed there.
    const ino_t old_inode = inode_of(target);
    const pid_t held = start(command({"strace", "-qq", "-o", "/dev/null", "-e", "trace=renameat2", "-e",
                                      "inject=renameat2:delay_exit=20000000"}),
                             tmpdir);
    int status = 0;
    while (inode_of(target) == old_inode && ::waitpid(held, &status, WNOHANG) == 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    const std::string lock = test::slurp(parent / ".t.fuzzysmc-lock");
    ASSERT_FALSE(lock.empty()) << "the lock file names the run";
    const pid_t run = static_cast<pid_t>(std::stol(lock));
    ::kill(run, SIGKILL);
    ::kill(held, SIGKILL);  // strace would otherwise sit out the delay it was told to hold
    wait_for(held);
    exchange_killed = true;
    after_kills.emplace_back("killed right after the exchange", set_of(target));
    staged_old = set_of(parent / (".t.fuzzysmc-staging-" + std::to_string(run)));
    EXPECT_EQ(staged_old, before) << "the old set waits beside, whole, for the next run to remove it";
  } else {
    std::cerr << "note: strace is missing or ptrace is not allowed: only the random kills ran\n";
  }

  // The next run completes, and removes what the killed ones left.
  const pid_t last = start(command({}), tmpdir);
  const int status = wait_for(last);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the run after the kills failed";
  const Set new_set = set_of(target);
  EXPECT_NE(new_set, old_set);
  std::vector<std::string> beside, scratch_left;
  for (const auto& entry : fs::directory_iterator(parent)) beside.push_back(entry.path().filename().string());
  EXPECT_EQ(beside, std::vector<std::string>{"t"}) << "stale staging or lock left beside the target";
  for (const auto& entry : fs::directory_iterator(tmpdir)) scratch_left.push_back(entry.path().filename().string());
  EXPECT_THAT(scratch_left, ::testing::IsEmpty()) << "plot scratch folders of killed runs left in TMPDIR";

  for (const auto& [when, set] : after_kills) {
    EXPECT_TRUE(set == old_set || set == new_set)
        << when << " left " << listing(set) << "; the old set: " << listing(old_set) << "; the new: " << listing(new_set);
  }
  if (exchange_killed) {
    EXPECT_EQ(after_kills.back().second, new_set) << "after the exchange the target is the new set";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Commands, KillDuringOutput,
    ::testing::Values(KillPlan{"simulate", {"simulate", "--quiet", "--controller", "fuzzy"}, 6, 0.1, 11},
                      KillPlan{"tune", {"tune", "--quiet", "--controller", "classic", "--max-evals", "1000"}, 5, 1.0, 12},
                      KillPlan{"benchmark", {"benchmark", "--quick", "--quiet", "--tuning-evals", "2"}, 1, 7.0, 13, false}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

//! The paper's case on its reduced truth over a 2 s motion, written to `folder/fast.yaml`.
fs::path fast_scenario(const fs::path& folder) {
  return test::variant_of_paper(folder, "fast.yaml",
                                {{"  kind: mechanism", "  kind: reduced"}, {"  duration_s: 10", "  duration_s: 2"}});
}

//! Waits (30 s at most) until a staging folder of `target` exists: the run has passed its checks.
bool wait_for_staging(const fs::path& target) {
  const std::string prefix = "." + target.filename().string() + ".fuzzysmc-staging-";
  for (int i = 0; i < 30'000; ++i) {
    for (const auto& entry : fs::directory_iterator(target.parent_path()))
      if (entry.path().filename().string().starts_with(prefix)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

//! The entries beside `target` whose names start with `<target name>.fuzzysmc-<what>-`.
std::vector<fs::path> kept_beside(const fs::path& target, const std::string& what) {
  std::vector<fs::path> kept;
  for (const auto& entry : fs::directory_iterator(target.parent_path()))
    if (entry.path().filename().string().starts_with(target.filename().string() + ".fuzzysmc-" + what + "-"))
      kept.push_back(entry.path());
  return kept;
}

// Issue 20: `mkdir R; fuzzysmc simulate ... --out R & sleep 0.6; echo precious > R/notes.txt; wait`
// deleted notes.txt (exit 0). The run is held for a second at each rename (strace), so that the
// folder surely appears while it runs; without strace the test races the run's own work.
TEST(OutputDuringARun, AFolderMadeAtTheTargetWhileARunWritesIsGivenBackWithItsFile) {
  const test::ScratchFolder scratch("appears-during-run");
  const fs::path scenario = fast_scenario(scratch), target = scratch / "R";
  std::vector<std::string> command = {FSMC_EXECUTABLE, "simulate", "--quiet", "--controller", "fuzzy",
                                      "--scenario", scenario.string(), "--out", target.string()};
  if (strace_works())
    command.insert(command.begin(), {"strace", "-qq", "-o", "/dev/null", "-e", "trace=renameat2", "-e",
                                     "inject=renameat2:delay_enter=1000000"});
  const pid_t run = start(command, scratch);
  ASSERT_TRUE(wait_for_staging(target));
  fs::create_directory(target);
  std::ofstream(target / "notes.txt") << "precious\n";
  const int status = wait_for(run);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1) << "a publish given back is not a success";
  EXPECT_EQ(test::tree_of(target), (std::map<std::string, std::string>{{"notes.txt", "precious\n"}}));
  const std::vector<fs::path> kept = kept_beside(target, "unpublished");
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_TRUE(fs::exists(kept[0] / "metrics.json")) << "the new result is kept whole beside";
  EXPECT_TRUE(fs::exists(kept[0] / "trace.csv"));
}

// The same folder, and the run killed right after its exchange took the folder out of the target:
// the next run clears only what a marker lists, so the user's file survives at a visible name.
TEST(OutputDuringARun, AUsersFileTakenOutByAKilledExchangeIsKeptByTheNextRun) {
  if (!strace_works()) GTEST_SKIP() << "strace is missing or ptrace is not allowed";
  const test::ScratchFolder scratch("appears-then-killed");
  const fs::path scenario = fast_scenario(scratch), target = scratch / "R";
  auto command = [&](std::vector<std::string> prefix) {
    for (const std::string& word : {std::string(FSMC_EXECUTABLE), std::string("simulate"), std::string("--quiet"),
                                    std::string("--controller"), std::string("fuzzy"), std::string("--scenario"),
                                    scenario.string(), std::string("--out"), target.string()})
      prefix.push_back(word);
    return prefix;
  };
  // Each file's fsync is held a while, so that the folder surely appears before the publish,
  // which then exchanges at once; that first rename is held at its exit.
  const pid_t held = start(command({"strace", "-qq", "-o", "/dev/null", "-e", "trace=fsync,renameat2", "-e",
                                    "inject=fsync:delay_enter=300000", "-e",
                                    "inject=renameat2:delay_exit=20000000:when=1"}),
                           scratch);
  ASSERT_TRUE(wait_for_staging(target));
  fs::create_directory(target);
  std::ofstream(target / "notes.txt") << "precious\n";
  const ino_t users = inode_of(target);
  int status = 0;
  while (inode_of(target) == users && ::waitpid(held, &status, WNOHANG) == 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const std::string lock = test::slurp(scratch / ".R.fuzzysmc-lock");
  ASSERT_FALSE(lock.empty());
  ::kill(static_cast<pid_t>(std::stol(lock)), SIGKILL);
  ::kill(held, SIGKILL);
  wait_for(held);

  ASSERT_EQ(wait_for(start(command({}), scratch)), 0) << "the next run";
  EXPECT_TRUE(fs::exists(target / "metrics.json"));
  const std::vector<fs::path> kept = kept_beside(target, "kept");
  ASSERT_EQ(kept.size(), 1u) << "the user's folder, moved out of the staging name";
  EXPECT_EQ(test::tree_of(kept[0]), (std::map<std::string, std::string>{{"notes.txt", "precious\n"}}));
}

}  // namespace
}  // namespace fsmc
