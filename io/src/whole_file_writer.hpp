// Internal to fsmc::io: the one function that puts bytes into a file. Every output goes through
// it: replace_files() (a temporary beside the target, then a rename), OutputFolder::write() (the
// staging folder, then one rename of the folder) and the plots' scratch files.
#pragma once

#include <filesystem>
#include <string_view>

namespace fsmc::io::detail {

//! durable: an output, fsynced before it is renamed into place; scratch: a file that only lives
//! while one plot is drawn (a sync there would only wait for the disk).
enum class FileSync { durable, scratch };

//! Creates or truncates `file` and writes all of `content`; `durable` fsyncs it before closing, so
//! that the rename that publishes it never exposes a file whose bytes are not yet on the disk.
//! std::runtime_error "<named>: cannot write the file (<reason>)" on any failure.
void write_whole_file(const std::filesystem::path& file, std::string_view content,
                      const std::filesystem::path& named, FileSync sync = FileSync::durable);

}  // namespace fsmc::io::detail
