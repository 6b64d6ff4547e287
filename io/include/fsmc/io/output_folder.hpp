// Where the commands write, and how: one policy for every output, so that nothing a user had is
// lost and a result is always whole.
//
// A command's output folder (`simulate --out`, `tune --out`, `benchmark --out`) is an
// OutputFolder. Its files are written into a staging folder beside the target
// (`.NAME.fuzzysmc-staging-PID`) and published with one rename: when the target exists the two
// folders are exchanged (renameat2 RENAME_EXCHANGE) and the old one removed, otherwise the
// staging folder is renamed. A SIGKILL at any moment therefore leaves the target either the old
// complete set or the new one. A folder fuzzysmc wrote holds the marker file `.fuzzysmc-output`;
// the target is refused (InputError: exit 2, one line, nothing touched) when it
//   - is empty text, the root folder, the home folder, the current folder or one of its parents,
//   - holds an input of the run (is the folder of an input file, or one of its parents),
//   - is a file, a symbolic link or a mount point,
//   - exists, is not empty and has no marker (fuzzysmc did not write it).
// A lock (flock on `.NAME.fuzzysmc-lock` beside the target) is held from the check to the
// publish: a second run into the same folder fails at once (exit 2) instead of racing the first.
// What killed runs left is removed by the next run: under the lock, every staging folder of the
// target (each belonged to a run that held the lock, so it has ended); temporaries and plot
// scratch folders when the process named by the PID in their name has ended.
//
// Single output files (`identify --out plant.yaml`, `--plot fit.png`, `--make-sample`) are
// replace_files(): each written to `.NAME.fuzzysmc-tmp-PID` in its own folder, then renamed over
// its target when every one is written.
#pragma once

#include <filesystem>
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
  void write(const std::filesystem::path& relative, std::string_view content) const;
  //! Writes the marker and moves the staging folder into place with one rename.
  void publish();

private:
  void set_up(const std::filesystem::path& parent, const std::string& option);
  void release() noexcept;

  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::filesystem::path lock_file_;
  int lock_fd_ = -1;
  std::vector<std::filesystem::path> created_parents_;  // outermost first
  bool published_ = false;
};

//! Checks a single output file before the run: not empty text, not a folder, not anything but a
//! regular file if it exists (e.g. /dev/null), not one of `inputs`. InputError naming `option`.
void check_output_file(const std::filesystem::path& file, std::span<const std::filesystem::path> inputs,
                       std::string_view option);

//! Writes every file to a temporary beside its target (creating missing folders), then renames
//! each into place; a failure before the renames leaves no new file behind. std::runtime_error
//! naming the file.
void replace_files(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

//! Removes the entries of `folder` named `<prefix><PID>` or `<prefix><PID>-...` whose process has
//! ended (what a killed run left). Errors are ignored: this is cleaning, not the job.
void remove_stale_entries(const std::filesystem::path& folder, std::string_view prefix);

}  // namespace fsmc::io
