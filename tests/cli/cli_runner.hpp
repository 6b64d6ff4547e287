// Runs the real `fuzzysmc` executable as a user would, capturing its exit code and output.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "support/scratch_folder.hpp"

namespace fsmc::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;  //!< stdout
  std::string err;  //!< stderr
};

//! Lines of a text (its newlines): a failing command's stderr must be one.
inline std::size_t line_count(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

//! `fuzzysmc <arguments>` run from `folder` with `environment` ("NAME='value' ..." words) before it.
inline CommandResult run_fuzzysmc_in(const std::filesystem::path& folder, const std::string& environment,
                                     const std::string& arguments) {
  const ScratchFolder scratch("capture");
  const std::string command = "cd '" + folder.string() + "' && " + environment + " '" FSMC_EXECUTABLE "' " + arguments +
                              " >'" + (scratch / "out").string() + "' 2>'" + (scratch / "err").string() + "'";
  const int status = std::system(command.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(scratch / "out");
  r.err = slurp(scratch / "err");
  return r;
}

//! `fuzzysmc <arguments>` run from the source folder (so scenarios/ paths work).
inline CommandResult run_fuzzysmc(const std::string& arguments) { return run_fuzzysmc_in(FSMC_SOURCE_DIR, "", arguments); }

inline std::string paper_yaml() { return slurp(FSMC_SOURCE_DIR "/scenarios/paper.yaml"); }

struct Edit {
  std::string from;  //!< text of paper.yaml (its first occurrence)...
  std::string to;    //!< ...replaced by this
};

//! paper.yaml with `edits` applied in turn, written to `folder/name`.
inline std::string variant_of_paper(const std::filesystem::path& folder, const std::string& name,
                                    const std::vector<Edit>& edits) {
  std::string text = paper_yaml();
  for (const Edit& edit : edits) {
    const auto at = text.find(edit.from);
    if (at == std::string::npos) throw std::runtime_error("paper.yaml has no '" + edit.from + "'");
    text.replace(at, edit.from.size(), edit.to);
  }
  const auto path = folder / name;
  std::ofstream(path) << text;
  return path.string();
}

//! Every file and folder below `root` (relative names), with each file's bytes ("<folder>" for a
//! folder): to show that a refused run left a folder as it was.
inline std::map<std::string, std::string> tree_of(const std::filesystem::path& root) {
  std::map<std::string, std::string> tree;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
    tree[std::filesystem::relative(entry.path(), root).string()] =
        entry.is_regular_file() ? slurp(entry.path()) : "<folder>";
  return tree;
}

//! paper.yaml on a 10 mm move in 1 s (1.3 s in all), written to `folder/short.yaml`, so that a
//! tuning run takes a moment. The tuner works on the model (the scenario's `plant`, a reduced
//! truth), as an engineer tunes in simulation; `simulate` runs the scenario's truth. With the
//! reduced truth both run the same plant, so the tuned cost can be reproduced exactly.
inline std::string short_scenario(const std::filesystem::path& folder) {
  return variant_of_paper(folder, "short.yaml",
                          {{"kind: mechanism", "kind: reduced"},
                           {"end_mm: [300, 300]", "end_mm: [260, 260]"},
                           {"duration_s: 10", "duration_s: 1"},
                           {"rest_before_s: 0.5", "rest_before_s: 0.1"},
                           {"rest_after_s: 1.0", "rest_after_s: 0.2"}});
}

}  // namespace fsmc::test
