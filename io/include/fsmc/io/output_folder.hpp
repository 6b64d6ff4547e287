// Where the commands write, and how: one policy for every output, so that nothing a user had is
// lost and a result is always whole.
//
// A command's output folder (`simulate --out`, `tune --out`, `benchmark --out`) is an
// OutputFolder. Its files are written into a staging folder beside the target
// (`.NAME.fuzzysmc-staging-PID`) and published with one rename: when the target exists the two
// folders are exchanged (renameat2 RENAME_EXCHANGE), otherwise the staging folder is renamed
// (RENAME_NOREPLACE). A SIGKILL at any moment therefore leaves the target either the old
// complete set or the new one.
//
// A folder fuzzysmc wrote holds the marker `.fuzzysmc-output`, which lists every file the run
// wrote; what it lists is all that any later run may delete (result_manifest.hpp). The target is
// refused (InputError: exit 2, one line, nothing touched) when it
//   - is empty text, the root folder, the home folder or one of its parents, the current folder
//     or one of its parents,
//   - holds an input of the run (is the folder of an input file, or one of its parents),
//   - is a file, a symbolic link or a mount point,
//   - exists, is not empty and has no marker (fuzzysmc did not write it), or holds anything its
//     marker does not list (a user's file added to a result).
// What appears at the target while a run writes cannot be refused up front: at publish, the set
// the exchange took out of the target is checked, and when it holds anything its marker does
// not list the target is given back as it was, the new result is kept at
// `NAME.fuzzysmc-unpublished-PID` beside it, and the run fails saying where (exit 1).
// A lock (flock on `.NAME.fuzzysmc-lock` beside the target) is held from the check to the
// publish: a second run into the same folder fails at once (exit 2) instead of racing the first.
// What killed runs left is cleared by the next run under the lock: the listed files of every
// staging folder of the target (anything unlisted there is moved to `NAME.fuzzysmc-kept-PID`);
// temporaries and plot scratch folders when the process named by the PID in their name has ended.
//
// Single output files (`identify --out plant.yaml`, `--plot fit.png`, `--make-sample`) are
// replace_files(): each written to `.NAME.fuzzysmc-tmp-PID` in its own folder, then renamed over
// its target when every one is written.
#pragma once

#include <filesystem>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fsmc::io {

//! The file that marks a folder as fuzzysmc's own output (which a later run may replace whole).
inline constexpr std::string_view output_marker = ".fuzzysmc-output";

class OutputFolder {
public:
  //! Checks `target` against the policy (`inputs`: the files and folders the run reads; `option`:
  //! the flag named in messages), takes the lock, removes what dead runs left and creates the
  //! staging folder. InputError on a refusal or when another run holds the lock.
  OutputFolder(std::filesystem::path target, std::span<const std::filesystem::path> inputs,
               std::string option = "--out");
  //! Unpublished: the staging folder and the parent folders this object created are removed.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  [[nodiscard]] const std::filesystem::path& target() const noexcept { return target_; }
  //! Where the files go until publish().
  [[nodiscard]] const std::filesystem::path& staging() const noexcept { return staging_; }
  //! Writes `content` to `relative` inside the staging folder (creating its subfolders);
  //! std::runtime_error naming the target's file when it cannot.
  //! The file is listed in the staging folder's marker before it is written.
  void write(const std::filesystem::path& relative, std::string_view content);
  //! Moves the staging folder into place with one rename (an exchange when the target exists),
  //! then removes what the old set's marker lists. When the old set holds anything its marker does
  //! not list (files put at the target during the run), the target is given back as it was, the
  //! new result is kept at `NAME.fuzzysmc-unpublished-PID` beside it, and std::runtime_error says
  //! where.
  void publish();

private:
  void set_up(const std::filesystem::path& parent, const std::string& option);
  void retire(const std::filesystem::path& old, bool exchanged);
  void release() noexcept;

  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::filesystem::path lock_file_;
  int lock_fd_ = -1;
  std::vector<std::filesystem::path> created_parents_;  // outermost first
  std::set<std::string> written_;                      // what the marker lists so far
  bool published_ = false;
};

//! Checks a single output file before the run: not empty text, not a folder, not anything but a
//! regular file if it exists (e.g. /dev/null), not one of `inputs`. InputError naming `option`.
void check_output_file(const std::filesystem::path& file, std::span<const std::filesystem::path> inputs,
                       std::string_view option);

//! An output file and the flag that named it.
struct NamedOutput {
  std::filesystem::path file;
  std::string_view option;
};

//! check_output_file for each, and no two of them the same file (by name or, when both exist,
//! through a link): InputError naming the second flag.
void check_output_files(std::span<const NamedOutput> outputs, std::span<const std::filesystem::path> inputs);

//! Writes every file to a temporary beside its target (creating missing folders), then renames
//! each into place; a failure before the renames leaves no new file behind. std::runtime_error
//! naming the file.
void replace_files(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

//! Removes the entries of `folder` named `<prefix><PID>` or `<prefix><PID>-...` whose process has
//! ended (what a killed run left). Errors are ignored: this is cleaning, not the job.
void remove_stale_entries(const std::filesystem::path& folder, std::string_view prefix);

}  // namespace fsmc::io
