// Internal to fsmc::io: what a result folder of fuzzysmc's holds, and the removal that deletes
// that and nothing else.
//
// The marker `.fuzzysmc-output` of an output folder lists, one per line under `files:`, every file
// the run wrote there (relative, with `/`). The list is the only licence to delete: a later run
// into the folder, or the clean-up of what a killed run left, removes the listed regular files,
// the folders that held them once they are empty, the marker and the folder, and nothing else.
// A file a user adds to a result, or a folder made at the target while a run writes, is therefore
// never deleted, however the moments fall: a race can at most leave something where it was.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fsmc::io::detail {

//! What a marker says.
struct Manifest {
  //! False for the marker of a fuzzysmc that did not list its files: nothing in it may be removed.
  bool lists_files = false;
  std::vector<std::string> files;  //!< relative paths, each checked to stay inside the folder
};

//! The text a new marker starts with; each written file is then appended as a line of its own.
[[nodiscard]] std::string manifest_header();

//! Appends `relative` (a clean relative path, see is_clean_relative) to the marker of `folder`.
//! std::runtime_error naming `named` when it cannot.
void append_to_manifest(const std::filesystem::path& folder, const std::string& relative,
                        const std::filesystem::path& named);

//! True for a relative path without empty, `.` or `..` components and without a line break:
//! one that names something inside its folder and fits one line of the marker.
[[nodiscard]] bool is_clean_relative(std::string_view relative);

//! The marker of `folder`, or nullopt when it has none (or it cannot be read).
[[nodiscard]] std::optional<Manifest> read_manifest(const std::filesystem::path& folder);

//! The entries below `folder` that its marker does not account for (relative names, sorted):
//! files and links not listed, a link or anything but a regular file at a listed name, folders
//! that hold no listed file. Without a marker, every entry. `folder` itself when it is not a
//! folder (a file or a link put at the target).
[[nodiscard]] std::vector<std::string> unlisted_entries(const std::filesystem::path& folder);

//! Removes what the marker of `folder` lists, as the header says, never following a link. True
//! when the folder is gone (or was never there); false when something it does not list is left.
bool remove_listed(const std::filesystem::path& folder);

//! "a, b and 3 more": the first names of a list, for a one-line message.
[[nodiscard]] std::string some_names(const std::vector<std::string>& names);

}  // namespace fsmc::io::detail
